// The body of the mesh-loader targets: load the file, then build its BVH as a Mesh block would.
#pragma once

#include <cstdint>

#include "core/error.h"
#include "fuzz_common.h"
#include "geometry/mesh.h"

namespace raycast::fuzz {

template <class Loader>
int fuzzMesh(const std::uint8_t* data, std::size_t size, const char* extension, Loader load) {
    const std::string path = writeInput(data, size, extension);
    MeshGeometry geometry;
    try {
        geometry = load(path);
    } catch (const Error&) {
        return 0;
    }
    if (geometry.triangleCount() > 0) TriangleMesh mesh(path, std::move(geometry));
    return 0;
}

}  // namespace raycast::fuzz
