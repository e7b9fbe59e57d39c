// Triangle meshes: the triangles of one file, stored once (TriangleMesh), and the objects made of
// them (MeshInstance), each placed by its object's transform. Several Mesh blocks naming one file
// share one TriangleMesh: the scene's BVH holds the instances' world bounds, and a ray that
// reaches an instance is taken into the mesh's coordinates (SceneAccel, as for any object). The triangles' own BVH
// belongs to the acceleration layer (accel/mesh_accel.h), which answers the kind's
// intersections and surface details: SurfaceHit::part is then the triangle's index and u, v the
// barycentric weights of its vertices 1 and 2.
#pragma once

#include <cstdint>
#include <string>

#include "core/aabb.h"
#include "core/ray.h"
#include "core/transform.h"
#include "geometry/mesh_geometry.h"
#include "geometry/shape.h"

namespace raycast {

struct TriangleMesh {
    std::string  file;      // as the scene named it, for messages
    MeshGeometry geometry;
    Aabb         bounds;    // of the vertices, in the mesh's coordinates

    TriangleMesh(std::string file_, MeshGeometry geometry_);
};

// One object made of a mesh file's triangles, placed by its object's transform (Object::transform).
struct MeshInstance {
    std::uint32_t mesh = 0;  // index into Scene::meshData
    Aabb          bounds;    // the mesh's, in its own coordinates
};

MeshInstance placeMesh(const TriangleMesh& mesh, std::uint32_t meshIndex);

// A mesh's triangles are reached through their BVH (accel/mesh_accel.h).
template <>
inline constexpr bool hasInnerStructure<MeshInstance> = true;

Aabb bounds(const MeshInstance& instance);

// The three corners of triangle `triangle`, through the index array, in the mesh's coordinates.
struct TriangleCorners {
    Vec3 v0, v1, v2;
};
TriangleCorners cornersOf(const MeshGeometry& mesh, std::uint32_t triangle);

// The file's vertex normals at the hit, weighted by its barycentrics: the direction of the
// smooth shading normal in the mesh's coordinates, not normalised. The mesh must have normals.
Vec3 interpolatedNormal(const MeshGeometry& mesh, const SurfaceHit& hit);

// The file's texture coordinates at the hit, weighted by its barycentrics. The mesh must have them.
TextureCoordinates interpolatedTexcoords(const MeshGeometry& mesh, const SurfaceHit& hit);

inline Vec3 toVec3(const Float3& p) { return {p.x, p.y, p.z}; }

}  // namespace raycast
