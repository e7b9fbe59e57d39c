// The limits that keep a hostile or mistaken input from exhausting memory or time: each is
// checked where the input is read, and its error names the limit. docs/limits.md lists them all,
// with their messages and how to raise them (change the constant here and rebuild).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <fmt/core.h>

#include "scene/scene.h"

namespace raycast {

inline constexpr std::size_t   maxSceneFileBytes = 16u << 20;      // a scene file's size (16 MiB)
inline constexpr std::size_t   maxObjects        = 100'000;        // object blocks in one scene
inline constexpr std::size_t   maxLights         = 4096;           // Light blocks in one scene
inline constexpr int           maxImageSide      = 16384;          // Image.Width, Image.Height, --width, --height
inline constexpr std::int64_t  maxImagePixels    = 8192LL * 8192;  // width * height (a 768 MiB film)
inline constexpr int           maxSamples        = 65536;          // Image.Samples, --spp
inline constexpr std::int64_t  maxImageSamples   = 1LL << 32;      // width * height * samples
inline constexpr int           maxReflectionDepth = 64;            // Image.MaxDepth
inline constexpr int           maxFrames         = 1'000'000;      // Animation.Frames
inline constexpr std::uintmax_t maxMeshFileBytes  = 1ull << 30;     // a mesh file's size (1 GiB)
inline constexpr std::size_t   maxMeshTriangles  = 50'000'000;     // triangles of one mesh file
inline constexpr std::uintmax_t maxMoleculeFileBytes = 256ull << 20;  // a molecule file's size (256 MiB)
inline constexpr std::size_t   maxAtoms          = 1'000'000;      // atoms of one molecule file

// "" when the image settings are within the limits, else what is wrong. The per-key limits
// (side, samples, depth) are checked by the scene builder at the key; this checks the products,
// also after the command line has overridden the size or the samples.
inline std::string imageSizeProblem(const ImageSettings& image) {
    const std::int64_t pixels = static_cast<std::int64_t>(image.width) * image.height;
    if (pixels > maxImagePixels)
        return fmt::format("an image of {} x {} = {} pixels exceeds the limit of {} pixels", image.width,
                           image.height, pixels, maxImagePixels);
    if (pixels * image.samples > maxImageSamples)
        return fmt::format("{} pixels x {} samples = {} samples exceeds the limit of {} samples per image", pixels,
                           image.samples, pixels * image.samples, maxImageSamples);
    return {};
}

}  // namespace raycast
