// The blob kind's inner structure (accel/inner_accel.h): each blob's terms in groups of four in
// the leaf order of an 8-wide BVH over their supports (accel/wide_bvh.h), built here from the
// Scene's plain terms, and the blob's ray queries and surface details through it
// (docs/implicit-surfaces.md, "Blob"). Rays and points come in the blob's own coordinates.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "accel/inner_accel.h"
#include "accel/wide_bvh.h"
#include "geometry/fast_exp.h"
#include "scene/scene.h"

namespace raycast {

// Four terms side by side, one WideBvh group, for the ray and point tests (AVX2 on Double4).
// Unused lanes have cutoff -inf, which no q passes, and strength 0.
struct BlobTermGroup {
    Double4 cx, cy, cz;  // centre x_i
    Double4 kx, ky, kz;  // falloff 1 / (2 sigma^2) per axis: q_i(x) = sum_j k_j (x_j - x_ij)^2
    Double4 cutoff;      // q beyond which the term is dropped: ln(|a_i| / (blobCutoff T))
    Double4 core;        // q below which a_i exp(-q) >= T by itself: ln(a_i / T); <= 0 if none
    Double4 strength;    // a_i
    Double4 inverseK;    // 2 sx^2 = 1 / kx, used where the blob is isotropic
};

// One blob ready for ray casting: its terms in the BVH's leaf order (so the terms a leaf holds
// lie together in memory), and the BVH.
struct BlobBvh {
    std::vector<BlobTermGroup> groups;  // term slot s is lane s % 4 of group s / 4
    std::vector<Colour> colour;         // per slot (ByElement only)
    WideBvh bvh;                        // group g is groups[g]
};

// The normal and the diffuse colour at a point, from one pass over the terms there: the
// shading needs both, and finding the terms costs more than evaluating them.
struct BlobShading {
    Vec3   normal;   // the outward normal -grad f / |grad f| (f grows inwards)
    Colour diffuse;  // Colour = ByElement: the terms' colours weighted by a_i exp(-q_i(p)) over
                     // the positive terms, `material` for a term without one; else `material`
};

template <>
class InnerAccel<Blob> {
public:
    // What one thread's blob queries keep from ray to ray: the buffers of the terms gathered
    // along a ray, and the terms at the last hit an intersection found, for the shading of that
    // hit (surfaceAt with the same scratch). Allocated on the thread's first blob ray.
    class Scratch {
    public:
        Scratch() : buffers_(nullptr, &destroy) {}

    private:
        friend class InnerAccel<Blob>;
        struct Buffers;
        static void destroy(Buffers* buffers);
        std::unique_ptr<Buffers, void (*)(Buffers*)> buffers_;
    };

    explicit InnerAccel(const Scene& scene);  // builds every blob's BVH

    const BlobBvh& structure(std::uint32_t blob) const { return blobs_[blob]; }  // of Scene::blobs[blob]

    bool intersect(const Blob& blob, std::uint32_t index, const Ray& ray, double tMin, double tMax, SurfaceHit& hit,
                   Scratch& scratch) const;
    bool occluded(const Blob& blob, std::uint32_t index, const Ray& ray, double tMin, double tMax,
                  Scratch& scratch) const;
    SurfaceDetail surfaceAt(const Blob& blob, std::uint32_t index, const Vec3& p, const SurfaceHit& hit,
                            const Colour& material, const Transform& worldFromObject, const Scratch& scratch) const;

    // BlobShading at p; with a scratch whose last intersection hit this blob at p, from the
    // terms it gathered, else from the BVH.
    BlobShading shadingAt(const Blob& blob, std::uint32_t index, const Vec3& p, const Colour& material,
                          const Scratch* scratch) const;
    // f(p), cut-off terms included as the intersection sees them.
    double field(const Blob& blob, std::uint32_t index, const Vec3& p) const;

private:
    // intersect and occluded: the first root, into *hit; with hit null, only whether there is one.
    bool firstHit(const Blob& blob, std::uint32_t index, const Ray& ray, double tMin, double tMax, SurfaceHit* hit,
                  Scratch& scratch) const;

    std::vector<BlobBvh> blobs_;  // blobs_[b] is Scene::blobs[b]'s
    std::uint64_t build_;         // this structure's serial number (see HitTerms)
};

}  // namespace raycast
