// The OBJ loader (scene/load_obj.h) on arbitrary bytes.
#include "fuzz_mesh.h"
#include "scene/load_obj.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return raycast::fuzz::fuzzMesh(data, size, ".obj", [](const std::string& path) { return raycast::loadObj(path); });
}
