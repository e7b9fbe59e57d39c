// The mesh kind's inner structure (accel/inner_accel.h): the triangles of each mesh file in
// their BVH (TriangleMesh::bvh), shared by the file's instances.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/frustum.h"
#include "accel/inner_accel.h"
#include "accel/tile_entry.h"
#include "scene/scene.h"

namespace raycast {

template <>
class InnerAccel<MeshInstance> {
public:
    explicit InnerAccel(const Scene& scene) : meshes_(scene.meshData) {}

    bool intersect(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin, double tMax,
                   SurfaceHit& hit) const;
    bool intersect(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin, double tMax,
                   SurfaceHit& hit, const TileEntry& entry) const;
    TileEntry entryFor(const MeshInstance& instance, std::uint32_t, const Frustum& frustum) const;
    bool occluded(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin, double tMax) const;
    // Smooth shading from the file's vertex normals; spawned rays leave along the triangle's own
    // normal, by the float test's margin (spawnOffset, geometry/mesh.h).
    SurfaceDetail surfaceAt(const MeshInstance& instance, std::uint32_t, const Vec3& p, const SurfaceHit& hit,
                            const Colour& material) const;

private:
    const std::vector<TriangleMesh>& meshes_;
};

}  // namespace raycast
