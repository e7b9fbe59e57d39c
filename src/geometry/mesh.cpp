#include "geometry/mesh.h"

namespace raycast {

TriangleMesh::TriangleMesh(std::string file_, MeshGeometry geometry_) : file(std::move(file_)), geometry(std::move(geometry_)) {
    for (const Float3& p : geometry.positions) bounds.grow(toVec3(p));
}

MeshInstance placeMesh(const TriangleMesh& mesh, std::uint32_t meshIndex) { return {meshIndex, mesh.bounds}; }

Aabb bounds(const MeshInstance& instance) { return instance.bounds; }

TriangleCorners cornersOf(const MeshGeometry& mesh, std::uint32_t triangle) {
    const std::uint32_t* idx = &mesh.indices[3 * std::size_t{triangle}];
    return {toVec3(mesh.positions[idx[0]]), toVec3(mesh.positions[idx[1]]), toVec3(mesh.positions[idx[2]])};
}

Vec3 interpolatedNormal(const MeshGeometry& mesh, const SurfaceHit& hit) {
    const std::uint32_t* idx = &mesh.indices[3 * std::size_t{hit.part}];
    return (1 - hit.u - hit.v) * toVec3(mesh.normals[idx[0]]) + hit.u * toVec3(mesh.normals[idx[1]]) +
           hit.v * toVec3(mesh.normals[idx[2]]);
}

TextureCoordinates interpolatedTexcoords(const MeshGeometry& mesh, const SurfaceHit& hit) {
    const std::uint32_t* idx = &mesh.indices[3 * std::size_t{hit.part}];
    const Float2 &t0 = mesh.texcoords[idx[0]], &t1 = mesh.texcoords[idx[1]], &t2 = mesh.texcoords[idx[2]];
    const double w0 = 1 - hit.u - hit.v;
    return {w0 * t0.u + hit.u * t1.u + hit.v * t2.u, w0 * t0.v + hit.u * t1.v + hit.v * t2.v};
}

}  // namespace raycast
