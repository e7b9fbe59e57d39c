// The renderer's spawn origin of a mesh hit from its geometric normal and offset alone
// (accel/mesh_spawn.h).
#include "accel/mesh_spawn.h"

#include <algorithm>
#include <cmath>

#include "accel/shape_queries.h"

namespace raycast {

Vec3 meshSpawnOrigin(const SceneAccel& accel, const Ray& ray, const Hit& hit) {
    // surfacePoint's relative offset (render/shading.cpp): a few ulps of the hit point's
    // coordinates and of its distance along the ray.
    constexpr double relativeOffset = 0x1.0p-28;
    const Scene& scene = accel.scene();
    const Object& object = scene.objects[hit.object];
    const Transform& t = object.transform == Object::untransformed ? shape_queries::identityTransform
                                                                   : scene.transforms[object.transform];
    const Vec3 p = ray.at(hit.surface.t);
    const InnerAccel<MeshInstance>::Spawn spawn =
        accel.inner().meshes.spawnAt(scene.meshes[object.shape.index], t.pointToObject(p), hit.surface, t);
    const Vec3 spawnNormal = dot(spawn.normal, ray.dir) > 0 ? -spawn.normal : spawn.normal;
    const double offset =
        std::max(relativeOffset * (maxComponent(abs(p)) + std::fabs(hit.surface.t) * length(ray.dir)), spawn.offset);
    return p + offset * spawnNormal;
}

}  // namespace raycast
