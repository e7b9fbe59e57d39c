#include "image/srgb.h"

#include <array>
#include <cmath>
#include <cstddef>

namespace raycast {
namespace {

// The table splits [0,1) into kBuckets equal buckets of linear values. The curve's steepest
// slope is 12.92 (its linear toe), so consecutive code thresholds lie at least
// 1 / (255 * 12.92) ~ 3.0e-4 apart, more than a bucket's width 1/4096 ~ 2.4e-4: a bucket holds
// at most one threshold, and one comparison after the lookup finishes the job exactly.
constexpr int kBuckets = 4096;

int referenceCode(float x) { return static_cast<int>(std::round(255.0 * srgbFromLinear(x))); }

struct SrgbTable {
    // threshold[k]: the smallest float whose code is >= k (k = 1..255); threshold[256] is a
    // sentinel above 1 so the comparison below never reads past the end.
    std::array<float, 257> threshold{};
    // code[b]: the code of the bucket's lowest value b / kBuckets.
    std::array<std::uint8_t, kBuckets> code{};

    SrgbTable() {
        for (int k = 1; k < 256; ++k) {
            // Start from the inverse curve at the rounding midpoint, then step by single floats
            // until the formula itself agrees: exact by construction, not by the inverse's
            // accuracy.
            double y = (k - 0.5) / 255.0;
            double inverse = y <= 12.92 * 0.0031308 ? y / 12.92 : std::pow((y + 0.055) / 1.055, 2.4);
            float t = static_cast<float>(inverse);
            while (referenceCode(t) < k) t = std::nextafter(t, 2.0f);
            while (referenceCode(std::nextafter(t, -1.0f)) >= k) t = std::nextafter(t, -1.0f);
            threshold[k] = t;
        }
        threshold[256] = 2.0f;
        int c = 0;
        for (int b = 0; b < kBuckets; ++b) {
            float low = static_cast<float>(b) / kBuckets;
            while (c < 255 && threshold[c + 1] <= low) ++c;
            code[b] = static_cast<std::uint8_t>(c);
        }
    }

    std::uint8_t encode(float x) const {
        if (!(x > 0.0f)) return 0;  // also catches NaN
        if (x >= 1.0f) return 255;
        // x * kBuckets is exact (a power of two) and below kBuckets for every float below 1.
        int c = code[static_cast<int>(x * kBuckets)];
        return static_cast<std::uint8_t>(c + (x >= threshold[c + 1]));
    }
};

const SrgbTable& srgbTable() {
    static const SrgbTable table;
    return table;
}

}  // namespace

double srgbFromLinear(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

std::uint8_t srgb8FromLinear(float linear) { return srgbTable().encode(linear); }

std::uint8_t quantise8(float linear) {
    if (!(linear > 0.0f)) return 0;
    if (linear >= 1.0f) return 255;
    // In double, 255 * x + 0.5 is exact for every float x, so this rounds halves up, exactly.
    return static_cast<std::uint8_t>(static_cast<double>(linear) * 255.0 + 0.5);
}

std::vector<std::uint8_t> encode8Bit(const Image& image, Encoding encoding) {
    std::vector<std::uint8_t> out(image.rgb.size());
    if (encoding == Encoding::Srgb) {
        const SrgbTable& table = srgbTable();
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = table.encode(image.rgb[i]);
    } else {
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = quantise8(image.rgb[i]);
    }
    return out;
}

}  // namespace raycast
