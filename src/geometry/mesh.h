// Triangle meshes: the triangles of one file, stored once with their BVH (TriangleMesh), and the
// objects that place them in the scene (MeshInstance), each with its own transform. Several
// Mesh blocks naming one file share one TriangleMesh: the scene's BVH holds the instances'
// world bounds, and a ray that reaches an instance is taken into the mesh's coordinates.
//
// Per-kind interface of shape.h; SurfaceHit::part is the triangle's index and u, v are the
// barycentric weights of its vertices 1 and 2.
#pragma once

#include <cstdint>
#include <string>

#include "accel/frustum.h"
#include "accel/triangle_bvh.h"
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
    TriangleBvh  bvh;

    TriangleMesh(std::string file_, MeshGeometry geometry_);  // builds the BVH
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
// Nearest triangle with tMin < t < tMax. The float watertight test picks the triangle; t is then
// recomputed in double from that triangle's plane, so the hit point is accurate to double
// precision and spawned rays need only a small offset (spawnOffset).
// `start` is where the traversal of the mesh's BVH begins: entryFor's answer for a bundle of rays
// holding `ray`, or the root (the overload without it).
bool intersect(const MeshInstance& instance, const TriangleMesh& mesh, const Ray& ray, double tMin, double tMax,
               SurfaceHit& hit, const TileEntry& start);
bool intersect(const MeshInstance& instance, const TriangleMesh& mesh, const Ray& ray, double tMin, double tMax,
               SurfaceHit& hit);
// Where the rays inside `frustum` (world space) enter the mesh's BVH (TriangleBvh::entryFor;
// ref TriangleBvh::emptyChild when they meet none of it). A transformed instance answers the
// root: its frustum would have to be taken into the mesh's space first.
TileEntry entryFor(const MeshInstance& instance, const TriangleMesh& mesh, const Frustum& frustum);
// Any triangle with tMin < t < tMax (shadow rays).
bool occluded(const MeshInstance& instance, const TriangleMesh& mesh, const Ray& ray, double tMin, double tMax);
// The triangle's own unit normal in world space, (v1 - v0) x (v2 - v0) transformed.
Vec3 normalAt(const MeshInstance& instance, const TriangleMesh& mesh, const Vec3& p, const SurfaceHit& hit);
// The file's vertex normals interpolated with the barycentrics (smooth shading), or the
// triangle's normal `flat` (normalAt's, which the caller has already) when the file has none;
// unit length, world space, not turned to the ray.
// Inline for the flat case, which needs nothing but the check: the call showed in the 4.5M
// mesh's time per pixel (docs/meshes.md).
Vec3 smoothNormalAt(const MeshInstance& instance, const TriangleMesh& mesh, const SurfaceHit& hit, const Vec3& flat);
inline Vec3 shadingNormalAt(const MeshInstance& instance, const TriangleMesh& mesh, const SurfaceHit& hit, const Vec3& flat) {
    return mesh.geometry.normals.empty() ? flat : smoothNormalAt(instance, mesh, hit, flat);
}
// How far a ray spawned at the hit must start off the triangle's plane, in world units, so that
// the float test cannot find the triangle again: a few float ulps of the coordinates it works
// with (the hit point's and the vertices', in the mesh's space), stretched by the transform.
double spawnOffset(const MeshInstance& instance, const TriangleMesh& mesh, const Vec3& p, const SurfaceHit& hit);

}  // namespace raycast
