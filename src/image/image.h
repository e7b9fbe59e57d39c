// A linear-RGB float image in memory, row 0 at the top. Image writers (image/write_image.h)
// know nothing of rays; the renderer knows nothing of file formats.
#pragma once

#include <cstddef>
#include <vector>

#include "core/large_buffer_allocator.h"
#include "core/vec.h"

namespace raycast {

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

}  // namespace raycast
