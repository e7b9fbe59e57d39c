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

// `scratch` is the one of the intersection that found the hit (SceneAccel::surfaceAt).
SurfacePoint surfacePoint(const SceneAccel& accel, const Ray& ray, const Hit& hit, TraversalScratch& scratch);
inline SurfacePoint surfacePoint(const SceneAccel& accel, const Ray& ray, const Hit& hit) {
    TraversalScratch scratch;
    return surfacePoint(accel, ray, hit, scratch);
}

class Shader {
public:
    explicit Shader(const SceneAccel& accel) : accel_(accel), scene_(accel.scene()) {}

    // Radiance along `ray`; `depth` counts reflections so far; `rays` counts every ray cast;
    // `entry` is where the ray enters the scene's BVH (SceneAccel::entryFor; rootEntry for any
    // ray); `scratch` is the calling thread's (SceneAccel's queries).
    Colour trace(const Ray& ray, int depth, std::uint64_t& rays, const TileEntry& entry,
                 TraversalScratch& scratch) const;
    Colour trace(const Ray& ray, int depth, std::uint64_t& rays, const TileEntry& entry = rootEntry) const {
        TraversalScratch scratch;
        return trace(ray, depth, rays, entry, scratch);
    }

    // The shading at a known hit (exposed for tests of each term).
    Colour shade(const Ray& ray, const Hit& hit, int depth, std::uint64_t& rays, TraversalScratch& scratch) const;
    Colour shade(const Ray& ray, const Hit& hit, int depth, std::uint64_t& rays) const {
        TraversalScratch scratch;
        return shade(ray, hit, depth, rays, scratch);
    }

private:
    const SceneAccel& accel_;
    const Scene& scene_;
};

}  // namespace raycast
