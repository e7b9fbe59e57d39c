// The command's EXR writer and reader (image/encoders.h, image/read_exr.h): those of the EXR
// module, loaded at the first .exr picture written or read (app/module_loader.h). The library
// (raycast_exr) defines the same functions with OpenEXR itself; the command links this file in
// its place (CMakeLists.txt, RAYCAST_EXR_ON_DEMAND).
#include <mutex>

#include "app/module_loader.h"
#include "image/encoders.h"
#include "image/exr_module.h"
#include "image/read_exr.h"

namespace raycast {
namespace {

const ExrModule& exrModule() {
    // Loaded once; a failure is thrown again at each use (std::call_once retries after a throw).
    static std::once_flag once;
    static const ExrModule* module = nullptr;
    std::call_once(once, [] {
        module = reinterpret_cast<ExrModuleEntry>(moduleEntry("raycast-exr.so", exrModuleEntryName, "EXR"))();
    });
    return *module;
}

}  // namespace

// The module's stream, behind this one's state.
struct ExrStream::State {
    ExrStream* stream;
    ~State() { exrModule().closeStream(stream); }
};

ExrStream::ExrStream(std::FILE* out, int width, int height, bool layers)
    : state_(new State{exrModule().openStream(out, width, height, layers)}),
      width_(width), height_(height), layers_(layers) {}
ExrStream::~ExrStream() = default;
void ExrStream::write(const Image& band) { exrModule().writeBand(*state_->stream, band); }
void ExrStream::write(const AovLayers& band) { exrModule().writeLayersBand(*state_->stream, band); }
void ExrStream::finish() { exrModule().finish(*state_->stream); }

void writeExr(std::FILE* out, const Image& image) { exrModule().writeImage(out, image); }
void writeExr(std::FILE* out, const AovLayers& layers) { exrModule().writeLayers(out, layers); }

Image decodeExr(const std::uint8_t* data, std::size_t size, std::uint64_t maxPixels) {
    return exrModule().decode(data, size, maxPixels);
}

}  // namespace raycast
