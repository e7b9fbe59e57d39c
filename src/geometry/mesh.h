// Triangle meshes: the triangles of one file, stored once (TriangleMesh), and the objects that
// place them in the scene (MeshInstance), each with its own transform. Several Mesh blocks
// naming one file share one TriangleMesh: the scene's BVH holds the instances' world bounds, and
// a ray that reaches an instance is taken into the mesh's coordinates. The triangles' own BVH
// belongs to the acceleration layer (accel/mesh_accel.h), which answers the kind's
// intersections and surface details: SurfaceHit::part is then the triangle's index and u, v the
// barycentric weights of its vertices 1 and 2.
#pragma once

#include <cstdint>
#include <string>

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/mesh_geometry.h"
#include "geometry/shape.h"

namespace raycast {

// x -> linear x + offset, in double.
struct Affine {
    double linear[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Vec3   offset;

    Vec3 vector(const Vec3& v) const {
        return {linear[0][0] * v.x + linear[0][1] * v.y + linear[0][2] * v.z,
                linear[1][0] * v.x + linear[1][1] * v.y + linear[1][2] * v.z,
                linear[2][0] * v.x + linear[2][1] * v.y + linear[2][2] * v.z};
    }
    Vec3 point(const Vec3& p) const { return vector(p) + offset; }
    // linear^T v: maps object-space normals to world space when applied with objectFromWorld.
    Vec3 transposedVector(const Vec3& v) const {
        return {linear[0][0] * v.x + linear[1][0] * v.y + linear[2][0] * v.z,
                linear[0][1] * v.x + linear[1][1] * v.y + linear[2][1] * v.z,
                linear[0][2] * v.x + linear[1][2] * v.y + linear[2][2] * v.z};
    }
};

Affine inverse(const Affine& a);  // `a` must be invertible
Affine compose(const Affine& outer, const Affine& inner);  // outer after inner
// The Mesh block's transform: scale, then rotate about x, then y, then z (degrees), then translate.
Affine scaleRotateTranslate(const Vec3& scale, const Vec3& rotateDegrees, const Vec3& translate);

struct TriangleMesh {
    std::string  file;      // as the scene named it, for messages
    MeshGeometry geometry;

    TriangleMesh(std::string file_, MeshGeometry geometry_) : file(std::move(file_)), geometry(std::move(geometry_)) {}
};

struct MeshInstance {
    std::uint32_t mesh = 0;          // index into Scene::meshData
    Affine        worldFromObject;
    Affine        objectFromWorld;
    double        worldScale = 1;    // Frobenius norm of worldFromObject's linear part (>= its largest stretch)
    Aabb          worldBounds;       // of the transformed vertices
    bool          identity = false;  // worldFromObject is exactly the identity: rays and normals are used as they are
};

MeshInstance placeMesh(const TriangleMesh& mesh, std::uint32_t meshIndex, const Affine& worldFromObject);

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

inline Vec3 toVec3(const Float3& p) { return {p.x, p.y, p.z}; }

}  // namespace raycast
