// A blob in a scene of its own, for the tests that ask a blob directly.
#pragma once

#include <utility>

#include "accel/scene_accel.h"
#include "geometry/blob.h"

namespace raycast {

// A blob alone in a scene, asked as the renderer asks it: through SceneAccel, which builds the
// term BVH (accel/blob_accel.h), with one scratch for its queries as one thread's (by default
// its own). The functions below give it the geometry functions' names.
class PlacedBlob {
public:
    explicit PlacedBlob(Blob blob, TraversalScratch* scratch = nullptr)
        : scene_(alone(std::move(blob))), accel_(scene_), scratch_(scratch ? *scratch : own_) {}

    const Blob& shape() const { return scene_.blobs[0]; }
    bool intersect(const Ray& ray, double tMin, double tMax, SurfaceHit& hit) const {
        Hit found;
        if (!accel_.intersect(ray, tMin, tMax, found, rootEntry, scratch_)) return false;
        hit = found.surface;
        return true;
    }
    bool occluded(const Ray& ray, double tMin, double tMax) const { return accel_.occluded(ray, tMin, tMax, scratch_); }
    BlobShading shadingAt(const Vec3& p, const Colour& material) const {
        return blobs().shadingAt(shape(), 0, p, material, &scratch_.blobs);
    }
    double field(const Vec3& p) const { return blobs().field(shape(), 0, p); }

private:
    static Scene alone(Blob blob) {
        Scene scene;
        scene.blobs.push_back(std::move(blob));
        scene.objects.push_back({{ShapeKind::Blob, 0}, 0});
        return scene;
    }
    const InnerAccel<Blob>& blobs() const { return accel_.inner().blobs; }

    Scene scene_;
    SceneAccel accel_;
    mutable TraversalScratch own_;
    TraversalScratch& scratch_;
};

inline bool intersect(const PlacedBlob& blob, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    return blob.intersect(ray, tMin, tMax, hit);
}
inline BlobShading shadingAt(const PlacedBlob& blob, const Vec3& p, const Colour& material) {
    return blob.shadingAt(p, material);
}
inline Vec3 normalAt(const PlacedBlob& blob, const Vec3& p, const SurfaceHit&) { return blob.shadingAt(p, {}).normal; }
inline Colour diffuseAt(const PlacedBlob& blob, const Vec3& p, const Colour& material) {
    return blob.shadingAt(p, material).diffuse;
}
inline double field(const PlacedBlob& blob, const Vec3& p) { return blob.field(p); }
inline Aabb bounds(const PlacedBlob& blob) { return bounds(blob.shape()); }

}  // namespace raycast
