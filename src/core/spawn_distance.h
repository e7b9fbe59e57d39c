// How far a spawned ray starts off its hit point, shared by the renderer's surface points
// (render/shading.cpp) and the mesh bench's shadow origins (bench/mesh_spawn.cpp), which must
// agree bit for bit (tests/mesh_spawn_test.cpp).
#pragma once

#include <algorithm>
#include <cmath>

#include "core/vec.h"

namespace raycast {

// Spawned rays start off the surface by a distance proportional to the magnitude of the
// numbers that produced the hit point, never by a fixed epsilon, so there is no acne at any
// scene scale (Wachter and Binder, "A Fast and Robust Method for Avoiding Self-Intersection",
// Ray Tracing Gems ch. 6; pbrt-v4 OffsetRayOrigin). p = o + t v carries a rounding error of a
// few ulps of max(|o|, t) <= |p| + t; the root solvers add more near tangency, so the margin is
// generous (2^-28 relative, ~10^7 double ulps) yet far below any visible feature. `shapeOffset`
// is the shape's own bound on its hit's error (SurfaceDetail::offset), which wins when larger.
inline double spawnDistance(const Vec3& p, double t, const Vec3& dir, double shapeOffset) {
    constexpr double relativeOffset = 0x1.0p-28;
    return std::max(relativeOffset * (maxComponent(abs(p)) + std::fabs(t) * length(dir)), shapeOffset);
}

}  // namespace raycast
