// Helpers shared by the tests of the query for rays that start inside an object
// (SceneAccel::intersectInside: inside_shortcut_test.cpp, inside_clear_test.cpp): random rays
// from a box's neighbourhood, and the check that the query's hit is the full query's.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "accel/scene_accel.h"

namespace raycast::test {

// A ray from a random point of `box` widened by `margin` of its extent on every side, in a
// random direction (unit length); false for the rare draw too short to give a direction.
inline bool randomRayNear(const Aabb& box, double margin, std::mt19937& rng, Ray& ray) {
    std::uniform_real_distribution<double> unit(-1, 1), within(-margin, 1 + margin);
    const Vec3 e = box.extent();
    const Vec3 origin = box.lo + Vec3{within(rng) * e.x, within(rng) * e.y, within(rng) * e.z};
    const Vec3 dir{unit(rng), unit(rng), unit(rng)};
    if (lengthSquared(dir) < 1e-6) return false;
    ray = Ray{origin, normalize(dir)};
    return true;
}

// Whether intersectInside, told the ray starts inside `object`, answers as intersect does: the
// same hit or miss, and for a hit the same object, distance and part. The full query's answer
// goes to `hit` (hit.object stays noObject on a miss).
inline ::testing::AssertionResult insideQueryMatches(const SceneAccel& accel, const Ray& ray, std::uint32_t object,
                                                     Hit& hit) {
    Hit full, inside;
    const bool a = accel.intersect(ray, 0.0, INFINITY, full);
    TraversalScratch scratch;
    const bool b = accel.intersectInside(ray, 0.0, INFINITY, inside, object, scratch);
    hit = a ? full : Hit{};
    if (a != b) return ::testing::AssertionFailure() << "intersect " << (a ? "hits" : "misses") << ", intersectInside does not";
    if (a && (full.object != inside.object || full.surface.t != inside.surface.t || full.surface.part != inside.surface.part))
        return ::testing::AssertionFailure() << "intersect hits object " << full.object << " at t " << full.surface.t
                                             << " part " << full.surface.part << ", intersectInside object "
                                             << inside.object << " at t " << inside.surface.t << " part "
                                             << inside.surface.part;
    return ::testing::AssertionSuccess();
}

}  // namespace raycast::test
