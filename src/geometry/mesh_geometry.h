// What a mesh file holds once read: float vertex positions, optional per-vertex normals and
// texture coordinates, and an index triple per triangle. Loaders (scene/load_mesh.h) produce it and have already checked it:
// every index is in range and every position is finite.
//
// Float keeps millions of triangles small and fast; the scene stays double elsewhere, and a mesh
// is placed in the scene by a double-precision transform (geometry/mesh.h).
//
// The arrays are in huge pages and `resize` leaves new elements unset (LargeBufferAllocator): a
// loader sizes them once and its threads write every element, so the pages are first touched in
// parallel rather than zeroed on one thread beforehand (docs/meshes.md, "Loading").
#pragma once

#include <cstdint>
#include <vector>

#include "core/large_buffer_allocator.h"

namespace raycast {

struct Float3 {
    float x, y, z;

    constexpr float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

struct Float2 {
    float u, v;
};

template <class T>
using MeshArray = std::vector<T, LargeBufferAllocator<T>>;

struct MeshGeometry {
    MeshArray<Float3>        positions;
    MeshArray<Float3>        normals;    // empty (flat shading) or one per position (smooth shading)
    MeshArray<Float2>        texcoords;  // empty (planar map) or one per position (OBJ vt, PLY u v)
    MeshArray<std::uint32_t> indices;  // three per triangle, counter-clockwise seen from outside

    std::size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace raycast
