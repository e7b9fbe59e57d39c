// The shading model of the scene format (docs/scene-format.md, "Shading"):
//   colour = m.Ambient
//          + sum over visible lights of  m.Diffuse * I * max(0, N.L) + m.Specular * I * max(0, R.V)^m.Shininess
//          + m.Reflection * trace(p, reflect(v, N))     while depth < MaxDepth
// with N turned to face the ray, V = -v, R = 2 (N.L) N - L, hard shadows, and Background for misses.
#pragma once

#include <cstdint>

#include "accel/scene_accel.h"

namespace raycast {

// Where a ray hit, with what the shading needs: computed once, for the closest hit.
struct SurfacePoint {
    Vec3 p;                  // hit point
    Vec3 normal;             // unit normal turned to face the incoming ray
    Vec3 geometricNormal;    // unit normal as the surface defines it (for --aov normal)
    Vec3 spawnNormal;        // unit geometric normal turned to face the incoming ray (`normal` may be smoothed)
    double offset;           // how far to move spawned rays off the surface along `spawnNormal`
    Colour diffuse;          // the material's diffuse colour, or the surface's own at p (a blob
                             // with Colour = ByElement)
};

SurfacePoint surfacePoint(const SceneAccel& accel, const Ray& ray, const Hit& hit);

class Shader {
public:
    explicit Shader(const SceneAccel& accel) : accel_(accel), scene_(accel.scene()) {}

    // Radiance along `ray`; `depth` counts reflections so far; `rays` counts every ray cast;
    // `entry` is where the ray enters the scene's BVH (SceneAccel::entryFor; rootEntry for any ray).
    Colour trace(const Ray& ray, int depth, std::uint64_t& rays, const TileEntry& entry = rootEntry) const;

    // The shading at a known hit (exposed for tests of each term).
    Colour shade(const Ray& ray, const Hit& hit, int depth, std::uint64_t& rays) const;

private:
    const SceneAccel& accel_;
    const Scene& scene_;
};

}  // namespace raycast
