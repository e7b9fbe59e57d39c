// Peak signal-to-noise ratio between two images, for golden-image tests.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include <fmt/core.h>

#include "core/error.h"
#include "image/image.h"

namespace raycast {

// 10 log10(peak^2 / MSE) with peak 1.0 and the mean squared error over every channel of every
// pixel, in dB; +inf for identical images. Throws Error when the sizes differ.
inline double psnr(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size())
        throw Error(fmt::format("psnr: images differ in size ({}x{} and {}x{})", a.width, a.height,
                                b.width, b.height));
    double sum = 0.0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) {
        double d = static_cast<double>(a.rgb[i]) - b.rgb[i];
        sum += d * d;
    }
    if (sum == 0.0) return std::numeric_limits<double>::infinity();
    return -10.0 * std::log10(sum / static_cast<double>(a.rgb.size()));
}

}  // namespace raycast
