// The shading model of the scene format (docs/scene-format.md, "Shading" and "Glass"):
//   colour = m.Ambient
//          + sum over visible lights of  m.Diffuse * I * max(0, N.L) + m.Specular * I * max(0, R.V)^m.Shininess
//          + kr * trace(p, reflect(v, N)) + kt * trace(p, refract(v, N, eta))    while depth < MaxDepth
// with N turned to face the ray, V = -v, R = 2 (N.L) N - L, Background for misses; kr and kt the
// Reflection and Transmission, or split by the Fresnel reflectance; shadow rays pass through
// transmissive surfaces, weighted by their Transmission; Beer's law inside absorbing objects;
// a disc light's terms averaged over stratified points of the disc.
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
    std::uint32_t material;  // index into Scene::materials: the object's, or its part's (a CSG operand)
};

// `scratch` is the one of the intersection that found the hit (SceneAccel::surfaceAt).
SurfacePoint surfacePoint(const SceneAccel& accel, const Ray& ray, const Hit& hit, TraversalScratch& scratch);
inline SurfacePoint surfacePoint(const SceneAccel& accel, const Ray& ray, const Hit& hit) {
    TraversalScratch scratch;
    return surfacePoint(accel, ray, hit, scratch);
}

// Which image sample a ray serves: a disc light's shadow points are drawn from the pattern of
// this pixel, sample and light (render/sampler.h), so they do not depend on the thread.
struct SampleId {
    std::uint64_t pixelKey = 0;  // pixelPatternKey(pixel)
    int           sample = 0;
};

class Shader {
public:
    explicit Shader(const SceneAccel& accel);

    // Radiance along `ray`; `depth` counts reflections and refractions so far; `rays` counts
    // every ray cast; `entry` is where the ray enters the scene's BVH (SceneAccel::entryFor;
    // rootEntry for any ray); `scratch` is the calling thread's (SceneAccel's queries).
    Colour trace(const Ray& ray, int depth, std::uint64_t& rays, const TileEntry& entry, TraversalScratch& scratch,
                 SampleId sample = {}) const;
    Colour trace(const Ray& ray, int depth, std::uint64_t& rays, const TileEntry& entry = rootEntry) const {
        TraversalScratch scratch;
        return trace(ray, depth, rays, entry, scratch);
    }

    // The shading at a known hit (exposed for tests of each term).
    Colour shade(const Ray& ray, const Hit& hit, int depth, std::uint64_t& rays, TraversalScratch& scratch,
                 SampleId sample = {}) const;
    Colour shade(const Ray& ray, const Hit& hit, int depth, std::uint64_t& rays) const {
        TraversalScratch scratch;
        return shade(ray, hit, depth, rays, scratch);
    }

    // What of a light reaches `origin` along the unit direction L within `distance`: 1 when no
    // surface lies between, 0 when an opaque one does; otherwise the product of the
    // Transmission of each surface passed and Beer's law inside each absorbing object.
    Colour visibility(const Vec3& origin, const Vec3& L, double distance, std::uint64_t& rays,
                      TraversalScratch& scratch) const;
    Colour visibility(const Vec3& origin, const Vec3& L, double distance, std::uint64_t& rays) const {
        TraversalScratch scratch;
        return visibility(origin, L, distance, rays, scratch);
    }

private:
    // Adds to `colour` the diffuse and specular terms of light of intensity I arriving along L
    // from `distance` away, times what of it reaches the point.
    void addLight(Colour& colour, const Material& m, const SurfacePoint& sp, const Vec3& origin, const Vec3& V,
                  const Vec3& L, double distance, const Colour& intensity, std::uint64_t& rays,
                  TraversalScratch& scratch) const;
    // The terms of a disc light (Radius > 0): the mean over its Samples stratified points.
    Colour discLight(const Light& light, std::size_t index, const Material& m, const SurfacePoint& sp,
                     const Vec3& origin, const Vec3& V, SampleId sample, std::uint64_t& rays,
                     TraversalScratch& scratch) const;

    const SceneAccel& accel_;
    const Scene& scene_;
    bool transmissive_;  // whether a material has Transmission: shadow rays then look past surfaces
};

}  // namespace raycast
