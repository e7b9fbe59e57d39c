// What the EXR module (raycast-exr.so, image/exr_module_entry.cpp) gives the command
// (app/exr_on_demand.cpp): the OpenEXR writer and reader of write_exr.cpp and read_exr.cpp, as
// plain function pointers. The module holds its own copy of the code they use; an Error they
// throw reaches the command's handlers, which match it by its type's name (the Itanium C++ ABI
// that GCC and Clang follow on Linux compares type_info names, not addresses).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "image/aov_layers.h"
#include "image/encoders.h"
#include "image/image.h"

namespace raycast {

struct ExrModule {
    void (*writeImage)(std::FILE* out, const Image& image);
    void (*writeLayers)(std::FILE* out, const AovLayers& layers);
    // A module's ExrStream, made and destroyed there.
    ExrStream* (*openStream)(std::FILE* out, int width, int height, bool layers);
    void (*closeStream)(ExrStream* stream);
    void (*writeBand)(ExrStream& stream, const Image& band);
    void (*writeLayersBand)(ExrStream& stream, const AovLayers& band);
    void (*finish)(ExrStream& stream);
    Image (*decode)(const std::uint8_t* data, std::size_t size, std::uint64_t maxPixels);
};

inline constexpr const char* exrModuleEntryName = "raycast_exr_module";
using ExrModuleEntry = const ExrModule* (*)();

}  // namespace raycast

extern "C" const raycast::ExrModule* raycast_exr_module();
