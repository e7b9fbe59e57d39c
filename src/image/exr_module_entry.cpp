// The EXR codec as a loadable module (raycast-exr.so): the command loads it for an .exr output
// or input only, so that a render of a PNG does not load and relocate OpenEXR's libraries (about
// 3.5 ms of CPU of every process: docs/speed.md, "Loading shared libraries"). Library users link
// the codec itself (raycast_exr).
#include "image/exr_module.h"

#include <memory>

#include "image/read_exr.h"

namespace raycast {
namespace {

const ExrModule kModule = {
    [](std::FILE* out, const Image& image) { writeExr(out, image); },
    [](std::FILE* out, const AovLayers& layers) { writeExr(out, layers); },
    [](std::FILE* out, int width, int height, bool layers) { return new ExrStream(out, width, height, layers); },
    [](ExrStream* stream) { delete stream; },
    [](ExrStream& stream, const Image& band) { stream.write(band); },
    [](ExrStream& stream, const AovLayers& band) { stream.write(band); },
    [](ExrStream& stream) { stream.finish(); },
    [](const std::uint8_t* data, std::size_t size, std::uint64_t maxPixels) { return decodeExr(data, size, maxPixels); },
};

}  // namespace
}  // namespace raycast

extern "C" const raycast::ExrModule* raycast_exr_module() { return &raycast::kModule; }
