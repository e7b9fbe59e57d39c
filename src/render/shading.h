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
#include <vector>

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
    std::uint64_t pixelKey = 0;  // pixelPatternKey(pixel); 0 where no lens and no disc light reads it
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

    // shade() at depth 0 of up to eight primary rays' hits (the lanes of `found`) into colours[i],
    // with the shadow rays towards each point or distant light cast as one packet
    // (SceneAccel::occluded8, which needs SceneAccel::packetQueries()), and the rays reflected
    // by a mirror (a material with Reflection and no Transmission) met from outside traced as a
    // packet too (SceneAccel::intersect8), their hits shaded so again: each colour, and the
    // count of rays, what shade() gives.
    void shadePacket(const Ray (&primary)[8], const Hit (&hits)[8], unsigned found, std::uint64_t& rays,
                     TraversalScratch& scratch, const SampleId (&samples)[8], Colour (&colours)[8]) const;

private:
    // The way to a light that is not a disc from p: unit L, and the distance (infinite for a
    // distant light).
    struct Way {
        Vec3 L;
        double distance;
    };
    // Inline: out of line, its result went through memory for every lane and light (3% of the
    // notes-style render's instructions).
    static Way towards(const Light& light, const Vec3& p) {
        if (light.kind != Light::Kind::Point) return {-light.direction, INFINITY};
        const Vec3 L = light.position - p;
        const double distance = length(L);
        return {L / distance, distance};
    }
    // trace() of a ray spawned from within object `inside` (SceneAccel::intersectInside).
    Colour traceInside(const Ray& ray, int depth, std::uint64_t& rays, std::uint32_t inside, TraversalScratch& scratch,
                       SampleId sample) const;
    // A hit's surface and what the light terms add to: shade()'s first step.
    struct Lit {
        SurfacePoint sp;
        const Material* m;
        Vec3 origin;  // where spawned rays leave, on the side the ray came from
        Vec3 V;
        Colour colour;  // the ambient term, then each light's as it is added
        bool lit;       // whether the lights add anything (not for clear glass)
    };
    Lit litAt(const Ray& ray, const Hit& hit, TraversalScratch& scratch) const;
    // shadePacket() at `depth`: shade() of each lane's hit (reflected rays' hits at depth > 0).
    void shadeLanes(const Ray (&primary)[8], const Hit (&hits)[8], unsigned found, int depth, std::uint64_t& rays,
                    TraversalScratch& scratch, const SampleId (&samples)[8], Colour (&colours)[8]) const;
    static Ray reflectedRay(const Ray& ray, const Lit& at);
    // shade()'s last step: the reflected and refracted terms and the absorption, after the lights.
    Colour beyond(const Ray& ray, const Hit& hit, const Lit& at, int depth, std::uint64_t& rays,
                  TraversalScratch& scratch, SampleId sample) const;
    // beyond()'s sum once its rays are traced, written once for beyond() and for shadeLanes()'s
    // mirror lanes (whose reflected rays are traced as a packet), so that both round alike: the
    // lights' colour, plus kr times the reflected ray's colour where a reflected ray was cast
    // (`traced` not null), plus the refracted term, then Beer's law (absorbed).
    static Colour beyondSum(const Lit& at, const Colour& kr, const Colour* traced, const Colour& refracted,
                            const Ray& ray, const Hit& hit);
    // What beyond() does with the hits of a material (beyondKinds).
    enum class Beyond : std::uint8_t { Plain, Mirror, Other };
    static std::vector<Beyond> beyondKinds(const Scene& scene);
    // beyond() of a hit whose material is Beyond::Plain: the colour as it is, with beyond()'s
    // addition of the (zero) refracted term below the last depth, which turns a -0 into +0.
    Colour plainBeyond(const Colour& colour, int depth) const {
        return depth >= scene_.image.maxDepth ? colour : colour + Colour{};
    }
    // Adds the diffuse and specular terms of the intensity I that reaches the point along L.
    [[gnu::always_inline]] inline void addReaching(Colour& colour, const Material& m, const SurfacePoint& sp, const Vec3& V, const Vec3& L,
                     double nDotL, const Colour& I) const;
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
    // Per object: whether its hits at the ray tree's last depth shade to exactly black (blackLeaves).
    std::vector<std::uint8_t> blackLeaf_;
    // Per material, what beyond() does with its hits (beyondKinds): for a Plain one plainBeyond()
    // gives its result without the call (beyond() and absorbed() were 6% of the notes-style
    // render's instructions, most of them for such hits); a Mirror one's lanes met from outside
    // have their reflected rays traced as a packet (shadeLanes).
    std::vector<Beyond> beyond_;
};

}  // namespace raycast
