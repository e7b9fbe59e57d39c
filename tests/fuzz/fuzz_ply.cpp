// The PLY loader (scene/load_ply.h) on arbitrary bytes.
#include "fuzz_mesh.h"
#include "scene/load_ply.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return raycast::fuzz::fuzzMesh(data, size, ".ply", [](const std::string& path) { return raycast::loadPly(path); });
}
