// A linear-RGB float image in memory, row 0 at the top. Image writers (image/write_image.h)
// know nothing of rays; the renderer knows nothing of file formats.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/large_buffer_allocator.h"
#include "core/vec.h"

namespace raycast {

// How 8-bit codes store linear values: the sRGB transfer curve (default) or the values as they
// are. Float outputs (PFM) are always linear.
enum class Encoding { Srgb, Linear };

struct Image {
    int width = 0;
    int height = 0;
    using Buffer = std::vector<float, LargeBufferAllocator<float>>;
    Buffer rgb;  // width * height * 3, row-major from the top-left pixel

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0.0f) {}

    float* pixel(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
    const float* pixel(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
    Colour at(int x, int y) const {
        const float* p = pixel(x, y);
        return {p[0], p[1], p[2]};
    }
    void set(int x, int y, const Colour& c) {
        float* p = pixel(x, y);
        p[0] = static_cast<float>(c.x);
        p[1] = static_cast<float>(c.y);
        p[2] = static_cast<float>(c.z);
    }
};

// A picture already encoded to 8-bit RGB codes (sRGB or linear, image/write_image.h's
// Encoding), row 0 at the top: what PNG, TGA and PPM store. Rendering straight into one
// (renderEncoded) touches a quarter of the memory of a float Image.
struct Image8 {
    int width = 0;
    int height = 0;
    using Buffer = std::vector<std::uint8_t, LargeBufferAllocator<std::uint8_t>>;
    Encoding encoding = Encoding::Srgb;
    Buffer rgb;  // width * height * 3 codes, row-major from the top-left pixel

    Image8() = default;
    Image8(int w, int h, Encoding e)  // codes unset
        : width(w), height(h), encoding(e), rgb(static_cast<std::size_t>(w) * h * 3) {}

    const std::uint8_t* row(int y) const { return &rgb[static_cast<std::size_t>(y) * width * 3]; }
};

}  // namespace raycast
