// The body of the mesh-loader targets: load the file, then build its BVH as the mesh kind's
// acceleration structure does (accel/mesh_accel.h).
#pragma once

#include <cstdint>

#include "accel/triangle_bvh.h"
#include "core/error.h"
#include "fuzz_common.h"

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
    if (geometry.triangleCount() > 0) const TriangleBvh bvh(geometry);
    return 0;
}

}  // namespace raycast::fuzz
