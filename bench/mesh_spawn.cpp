// The renderer's spawn origin of a mesh hit from its geometric normal and offset alone
// (bench/mesh_spawn.h).
#include "mesh_spawn.h"

#include "accel/shape_queries.h"
#include "core/spawn_distance.h"

namespace raycast {

Vec3 meshSpawnOrigin(const SceneAccel& accel, const Ray& ray, const Hit& hit) {
    const Scene& scene = accel.scene();
    const Object& object = scene.objects[hit.object];
    const Transform& t = object.transform == Object::untransformed ? shape_queries::identityTransform
                                                                   : scene.transforms[object.transform];
    const Vec3 p = ray.at(hit.surface.t);
    const InnerAccel<MeshInstance>::Spawn spawn =
        accel.inner().meshes.spawnAt(scene.meshes[object.shape.index], t.pointToObject(p), hit.surface, t);
    const Vec3 spawnNormal = dot(spawn.normal, ray.dir) > 0 ? -spawn.normal : spawn.normal;
    return p + spawnDistance(p, hit.surface.t, ray.dir, spawn.offset) * spawnNormal;
}

}  // namespace raycast
