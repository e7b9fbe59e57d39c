#include "accel/mesh_accel.h"

namespace raycast {

bool InnerAccel<MeshInstance>::intersect(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin,
                                         double tMax, SurfaceHit& hit) const {
    return raycast::intersect(instance, meshes_[instance.mesh], ray, tMin, tMax, hit);
}

bool InnerAccel<MeshInstance>::intersect(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin,
                                         double tMax, SurfaceHit& hit, const TileEntry& entry) const {
    const TriangleMesh& mesh = meshes_[instance.mesh];
    return entry.ref == 0 ? raycast::intersect(instance, mesh, ray, tMin, tMax, hit)
                          : raycast::intersect(instance, mesh, ray, tMin, tMax, hit, entry);
}

// The mesh's root is the entry 0, as the scene BVH's is (SceneAccel::entryFor).
TileEntry InnerAccel<MeshInstance>::entryFor(const MeshInstance& instance, std::uint32_t, const Frustum& frustum) const {
    const TriangleMesh& mesh = meshes_[instance.mesh];
    TileEntry entry = raycast::entryFor(instance, mesh, frustum);
    if (entry.ref == mesh.bvh.root()) entry.ref = 0;
    return entry;
}

bool InnerAccel<MeshInstance>::occluded(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin,
                                        double tMax) const {
    return raycast::occluded(instance, meshes_[instance.mesh], ray, tMin, tMax);
}

SurfaceDetail InnerAccel<MeshInstance>::surfaceAt(const MeshInstance& instance, std::uint32_t, const Vec3& p,
                                                  const SurfaceHit& hit, const Colour& material) const {
    const TriangleMesh& mesh = meshes_[instance.mesh];
    SurfaceDetail d;
    d.normal = normalAt(instance, mesh, p, hit);
    d.shadingNormal = shadingNormalAt(instance, mesh, hit, d.normal);
    d.offset = spawnOffset(instance, mesh, p, hit);
    d.diffuse = material;
    return d;
}

}  // namespace raycast
