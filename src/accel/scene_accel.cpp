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

bool SceneAccel::intersect(const Ray& ray, double tMin, double tMax, Hit& hit) const {
    bool found = false;
    for (std::uint32_t object : unbounded_) {
        if (intersectShape(scene_, scene_.objects[object].shape, ray, tMin, tMax, hit.surface)) {
            tMax = hit.surface.t;
            hit.object = object;
            found = true;
        }
    }
    found |= bvh_.intersect(ray, tMin, tMax, [&](std::uint32_t prim, double& tFar) {
        const std::uint32_t object = bounded_[prim];
        SurfaceHit candidate;
        if (!intersectShape(scene_, scene_.objects[object].shape, ray, tMin, tFar, candidate)) return false;
        tFar = candidate.t;
        hit.surface = candidate;
        hit.object = object;
        return true;
    });
    return found;
}

bool SceneAccel::occluded(const Ray& ray, double tMin, double tMax) const {
    for (std::uint32_t object : unbounded_)
        if (occludedShape(scene_, scene_.objects[object].shape, ray, tMin, tMax)) return true;
    return bvh_.occluded(ray, tMin, tMax, [&](std::uint32_t prim) {
        return occludedShape(scene_, scene_.objects[bounded_[prim]].shape, ray, tMin, tMax);
    });
}

}  // namespace raycast
