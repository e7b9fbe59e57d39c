#include "accel/scene_accel.h"

#include "scene/shape_dispatch.h"

namespace raycast {

SceneAccel::SceneAccel(const Scene& scene) : scene_(scene) {
    std::vector<Aabb> boxes;
    for (std::uint32_t i = 0; i < scene.objects.size(); ++i) {
        const Aabb b = shapeBounds(scene, scene.objects[i].shape);
        if (b.finite()) {
            bounded_.push_back(i);
            boxes.push_back(b);
        } else {
            unbounded_.push_back(i);
        }
    }
    bvh_ = Bvh(boxes);
}

bool SceneAccel::intersect(const Ray& ray, double tMin, double tMax, Hit& hit, std::uint32_t entry) const {
    bool found = false;
    for (std::uint32_t object : unbounded_) {
        if (intersectShape(scene_, scene_.objects[object].shape, ray, tMin, tMax, hit.surface)) {
            tMax = hit.surface.t;
            hit.object = object;
            found = true;
        }
    }
    if (bounded_.size() == 1) {  // see occluded
        SurfaceHit candidate;
        if (entry == Bvh::noNode || !intersectShape(scene_, scene_.objects[bounded_[0]].shape, ray, tMin, tMax, candidate))
            return found;
        hit.surface = candidate;
        hit.object = bounded_[0];
        return true;
    }
    found |= bvh_.intersect(ray, tMin, tMax, [&](std::uint32_t prim, double& tFar) {
        const std::uint32_t object = bounded_[prim];
        SurfaceHit candidate;
        if (!intersectShape(scene_, scene_.objects[object].shape, ray, tMin, tFar, candidate)) return false;
        tFar = candidate.t;
        hit.surface = candidate;
        hit.object = object;
        return true;
    }, entry);
    return found;
}

bool SceneAccel::occluded(const Ray& ray, double tMin, double tMax) const {
    for (std::uint32_t object : unbounded_)
        if (occludedShape(scene_, scene_.objects[object].shape, ray, tMin, tMax)) return true;
    // A lone object (a scene of one mesh) goes straight to its own test: the BVH's box test
    // would only repeat the object's first cull, and it cost a sixth of a mesh ray's time.
    if (bounded_.size() == 1) return occludedShape(scene_, scene_.objects[bounded_[0]].shape, ray, tMin, tMax);
    return bvh_.occluded(ray, tMin, tMax, [&](std::uint32_t prim) {
        return occludedShape(scene_, scene_.objects[bounded_[prim]].shape, ray, tMin, tMax);
    });
}

}  // namespace raycast
