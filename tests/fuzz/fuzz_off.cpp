// The OFF loader (scene/load_off.h) on arbitrary bytes.
#include "fuzz_mesh.h"
#include "scene/load_off.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return raycast::fuzz::fuzzMesh(data, size, ".off", [](const std::string& path) { return raycast::loadOff(path); });
}
