// The limits that keep a hostile or mistaken input from exhausting memory or time. Sizes (the
// scene file, objects, atoms, the image) are bounded by memory (scene/memory_budget.h): what
// they are estimated to need must fit in what is available. What stays a constant here bounds
// time (samples, lights, reflections) or a count a format or an index type cannot exceed.
// docs/limits.md lists them all, with their messages.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include <fmt/core.h>

#include "core/error.h"
#include "scene/memory_budget.h"
#include "scene/scene.h"

namespace raycast {

inline constexpr std::size_t   maxObjects        = std::numeric_limits<std::uint32_t>::max();  // object ids are 32-bit
inline constexpr std::size_t   maxLights         = 4096;           // Light blocks in one scene
inline constexpr int           maxImageSide      = 1'000'000;      // Image.Width, Image.Height, --width, --height
inline constexpr int           maxSamples        = 65536;          // Image.Samples, --spp
inline constexpr std::int64_t  maxImageSamples   = 1LL << 32;      // width * height * samples
inline constexpr int           maxReflectionDepth = 64;            // Image.MaxDepth
inline constexpr int           maxFrames         = 1'000'000;      // Animation.Frames
inline constexpr std::uintmax_t maxMeshFileBytes  = 1ull << 30;     // a mesh file's size (1 GiB)
inline constexpr std::size_t   maxMeshTriangles  = 50'000'000;     // triangles of one mesh file

// The memory estimate of one object whose shape takes `shapeBytes`: its Object and shape, the
// spare capacity of the arrays they grow in (up to twice the size while one is reallocated),
// and its share of the acceleration structure built over the objects (its world box, its
// index and BVH nodes). Measured figures are in docs/limits.md.
inline constexpr std::uint64_t accelBytesPerObject = 96;
constexpr std::uint64_t estimatedObjectBytes(std::size_t shapeBytes) {
    return 2 * (sizeof(Object) + shapeBytes) + accelBytesPerObject;
}

// The memory estimate of one atom of a molecule file: its Gaussian term in the Blob (the term,
// its cutoff and support box), the term again in the blob's BVH leaf order with that BVH, and
// the atom record while the terms are made. Measured figures are in docs/limits.md.
inline constexpr std::uint64_t estimatedAtomBytes = 400;

// "" when the image settings are within the limits, else what is wrong. The per-key limits
// (side, samples, depth) are checked by the scene builder at the key; this checks the product,
// also after the command line has overridden the size or the samples. The memory the picture
// needs is the render command's to check: it depends on the output (a PNG is rendered in bands).
inline std::string imageSizeProblem(const ImageSettings& image) {
    const std::int64_t pixels = static_cast<std::int64_t>(image.width) * image.height;
    if (pixels * image.samples > maxImageSamples)
        return fmt::format("{} pixels x {} samples = {} samples exceeds the limit of {} samples per image", pixels,
                           image.samples, pixels * image.samples, maxImageSamples);
    return {};
}

// The memory one pixel of a picture takes: held whole, or in a band of a poster rendered in bands
// (app/poster.h), as rendered and on its way to the file, where the writer also keeps some rows
// of its own.
struct PixelCost {
    std::size_t whole;     // held whole: 3 codes, 12 a float film, 32 all AOV layers
    std::size_t band;      // of a band as rendered
    std::size_t file;      // of a band, and of the writer's rows, on the way to the file
    std::size_t fileRows;  // rows the writer keeps besides the band
};

// 8-bit codes (PNG, JPEG, TGA, PPM): the band's codes, its deflated bytes in flight (at most as
// many) and a PNG deflate band of 64 rows (or 1 MiB) waiting for its rows.
inline constexpr PixelCost codesPixelCost{3, 3, 3, 64};
// A float film (PFM, EXR): a band's floats and their half copies for the file; OpenEXR's two line
// buffers of 16 rows, each with its compressor's input and output, are within 128 rows of halves.
inline constexpr PixelCost floatsPixelCost{12, 12, 6, 128};
// The layers of `--aov all`: held whole, the colour and normal floats, depth and id (32 bytes); a
// band holds the four passes' float pictures and the depth and id layers made from them (56), and
// the file's channels (half colour and normal, float depth, uint id: 20) in its line buffers.
inline constexpr PixelCost layersPixelCost{32, 56, 20, 128};

// The memory of a picture `width` pixels wide rendered in bands of `rows` rows: the band as
// rendered and on its way to the file, the writer's own rows, and 1 MiB for the rest of the writer.
constexpr std::uint64_t bandedPictureBytes(std::uint64_t width, std::uint64_t rows, const PixelCost& cost) {
    return width * (rows * cost.band + (rows + cost.fileRows) * cost.file) + (1u << 20);
}

// Adds the picture's memory to the scene's estimate, or throws Error naming both figures: the
// picture held whole, or rendered in bands of `bandRows` rows (0: in one piece).
inline void reservePicture(MemoryBudget& memory, const ImageSettings& image, const PixelCost& cost, int bandRows = 0) {
    const std::uint64_t width = static_cast<std::uint64_t>(image.width);
    const std::uint64_t bytes = bandRows > 0 ? bandedPictureBytes(width, std::min(bandRows, image.height), cost)
                                             : width * static_cast<std::uint64_t>(image.height) * cost.whole;
    if (!memory.reserve(bytes))
        throw Error(memory.refusal(fmt::format("the scene with a {} x {} picture{}", image.width, image.height,
                                               cost.whole > 3 ? " as floats" : ""),
                                   memory.estimate() + bytes));
}

}  // namespace raycast
