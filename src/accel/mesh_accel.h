// The mesh kind's inner structure (accel/inner_accel.h): the triangles of each mesh file of the
// scene in their 8-wide BVH (accel/triangle_bvh.h), built here and shared by the file's
// instances, and the mesh's ray queries and surface details through it.
//
// Rays come in the mesh's coordinates (SceneAccel takes them there). Intersections are the
// nearest triangle with tMin < t < tMax: the float watertight test picks the triangle, then t is
// recomputed in double from that triangle's plane, so the hit point is accurate to double
// precision and spawned rays need only a small offset (SurfaceDetail::offset: a few float ulps
// of the coordinates the test works with, the hit point's and the vertices', in the mesh's space,
// stretched by the transform).
#pragma once

#include <cstdint>
#include <vector>

#include "accel/frustum.h"
#include "accel/inner_accel.h"
#include "accel/tile_entry.h"
#include "accel/triangle_bvh.h"
#include "scene/scene.h"

namespace raycast {

template <>
class InnerAccel<MeshInstance> {
public:
    explicit InnerAccel(const Scene& scene);  // builds every mesh file's BVH, each in parallel on oneTBB

    const TriangleBvh& bvh(std::uint32_t mesh) const { return bvhs_[mesh]; }  // of Scene::meshData[mesh]
    // What the build took, for --stats: seconds (wall clock), triangles, bytes of nodes and leaves.
    double buildSeconds() const { return buildSeconds_; }
    std::size_t triangleCount() const;
    std::size_t memoryBytes() const;

    bool intersect(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin, double tMax,
                   SurfaceHit& hit) const;
    // From where entryFor's answer for a bundle of rays holding `ray` says.
    bool intersect(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin, double tMax,
                   SurfaceHit& hit, const TileEntry& entry) const;
    // Where the rays inside `frustum` enter the mesh's BVH (TriangleBvh::entryFor).
    TileEntry entryFor(const MeshInstance& instance, std::uint32_t, const Frustum& frustum) const;
    // Any triangle with tMin < t < tMax (shadow rays).
    bool occluded(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin, double tMax) const;
    // Packets of up to eight rays (accel/packet_queries.h): the two queries above for the rays
    // set in `active`, ray i within (tMin, tMax[i]), each ray's answer the single-ray query's.
    // The rays that found a hit (hits[i] set), or that are blocked.
    unsigned intersect8(const MeshInstance& instance, std::uint32_t, const Ray* rays, unsigned active, double tMin,
                        const double (&tMax)[8], SurfaceHit (&hits)[8], const TileEntry& entry) const;
    unsigned occluded8(const MeshInstance& instance, std::uint32_t, const Ray* rays, unsigned active, double tMin,
                       const double (&tMax)[8]) const;
    // The triangle's own unit normal in world space, (v1 - v0) x (v2 - v0) transformed; the
    // file's vertex normals interpolated with the barycentrics to shade with (the flat normal
    // when the file has none, or where they cancel); the spawn offset of the float test.
    SurfaceDetail surfaceAt(const MeshInstance& instance, std::uint32_t, const Vec3& p, const SurfaceHit& hit,
                            const Colour& material, const Transform& worldFromObject) const;
    // What a spawned ray needs of the hit and no more (the shading normal, the colour and the
    // material left out): surfaceAt's geometric normal and offset, bit for bit (surfaceAt takes
    // them from here). For bench/mesh_bench.cpp, whose shadow rays need what Embree's side
    // computes and no more.
    struct Spawn {
        Vec3   normal;  // unit geometric normal in world space, not yet turned to the ray
        double offset;  // SurfaceDetail::offset
    };
    Spawn spawnAt(const MeshInstance& instance, const Vec3& p, const SurfaceHit& hit,
                  const Transform& worldFromObject) const;
    // The file's texture coordinates interpolated with the barycentrics, or the planar map of p
    // (the mesh's own x and y) when the file has none.
    TextureCoordinates textureCoordinates(const MeshInstance& instance, std::uint32_t, const Vec3& p,
                                          const SurfaceHit& hit) const;
    // The world box of the transformed vertices, tighter than that of the transformed box.
    Aabb worldBounds(const MeshInstance& instance, std::uint32_t, const Transform& worldFromObject) const;

private:
    bool intersectFrom(const MeshInstance& instance, const Ray& ray, double tMin, double tMax, SurfaceHit& hit,
                       const TileEntry* entry) const;

    const std::vector<TriangleMesh>& meshes_;
    std::vector<TriangleBvh> bvhs_;  // bvhs_[m] holds meshes_[m]'s triangles
    double buildSeconds_ = 0;
};

}  // namespace raycast
