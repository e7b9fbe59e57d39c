#include "image/srgb.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>

#include <immintrin.h>

namespace raycast {
namespace {

constexpr std::int32_t kOneBits = 0x3f800000;       // bit pattern of 1.0f
constexpr std::int32_t kInfinityBits = 0x7f800000;  // bit pattern of +infinity
constexpr std::int32_t kBaseBits = 0x39000000;  // bit pattern of 2^-13, below code 1's threshold

// x clipped to [lowest,1], NaN to lowest, returned as its bit pattern (non-negative floats order
// like their bits), `lowest` being a bit pattern too. Integer operations rather than float
// compares: GCC does not vectorise a float compare followed by float arithmetic under
// -ftrapping-math (the default), and these loops touch every pixel of every output.
inline std::int32_t clippedBits(float x, std::int32_t lowest) {
    std::int32_t i = std::bit_cast<std::int32_t>(x);
    i &= ~((kInfinityBits - (i & 0x7fffffff)) >> 31);  // all ones for NaN: NaN becomes +0
    return std::min(std::max(i, lowest), kOneBits);
}

int referenceCode(float x) { return static_cast<int>(std::round(255.0 * srgbFromLinear(x))); }

// Exact sRGB codes with one table read and one comparison. Bucket k holds the floats whose bit
// pattern less kBaseBits has k in bits 16 and up: 1/128 of a binade each. The curve's codes are
// further apart than that everywhere in [2^-13, 1] (at most 255 * slope * x / 128 < 0.9 codes
// per bucket), so a bucket holds at most one code threshold. Floats below 2^-13 all have code 0
// and share bucket 0.
class SrgbTable {
public:
    SrgbTable() {
        std::array<std::int32_t, 257>& threshold = threshold_;
        for (int k = 1; k < 256; ++k) {
            // Start from the inverse curve at the rounding midpoint, then step one float at a
            // time until the formula itself agrees: exact by construction, whatever the
            // inverse's accuracy.
            float t = static_cast<float>(linearFromSrgb((k - 0.5) / 255.0));
            while (referenceCode(t) < k) t = std::nextafter(t, 2.0f);
            while (referenceCode(std::nextafter(t, -1.0f)) >= k) t = std::nextafter(t, -1.0f);
            threshold[k] = std::bit_cast<std::int32_t>(t);
        }
        threshold[256] = kInfinityBits;

        int code = 0;
        for (std::size_t k = 0; k < entry_.size(); ++k) {
            std::int32_t low = kBaseBits + static_cast<std::int32_t>(k << 16);
            while (code < 255 && threshold[code + 1] <= low) ++code;
            std::int32_t offset = threshold[code + 1] - low;  // reached inside the bucket?
            entry_[k] = static_cast<std::uint32_t>(code) << 17 |
                        static_cast<std::uint32_t>(std::min(offset, 0x10000));
        }
    }

    // Entry: the code at the bucket's first float (bits 17 up) and the offset of the next code's
    // threshold from that float (low 17 bits; 0x10000, beyond every offset, when none is inside).
    std::uint8_t encode(float x) const {
        std::int32_t j = clippedBits(x, kBaseBits) - kBaseBits;
        std::uint32_t e = entry_.data()[j >> 16];
        return static_cast<std::uint8_t>((e >> 17) +
                                         (static_cast<std::uint32_t>(j & 0xffff) >= (e & 0x1ffff)));
    }

    // encode() of n values, eight at a time in AVX2 (the same integer operations on each lane,
    // the bucket's entry by one gather), the last n % 8 one by one: the same codes. One value at
    // a time, the table read and its operations were 30 instructions a value, a tenth of the
    // notes-style render's (docs/speed.md, "The notes-style render, eleventh session").
    void encode(const float* __restrict in, std::uint8_t* __restrict out, std::size_t n) const {
        const __m256i one = _mm256_set1_epi32(kOneBits), infinity = _mm256_set1_epi32(kInfinityBits);
        const __m256i base = _mm256_set1_epi32(kBaseBits), magnitude = _mm256_set1_epi32(0x7fffffff);
        const __m256i offsetBits = _mm256_set1_epi32(0xffff), entryOffsetBits = _mm256_set1_epi32(0x1ffff);
        const int* entries = reinterpret_cast<const int*>(entry_.data());
        std::size_t i = 0;
        for (; i + 8 <= n; i += 8) {
            __m256i x = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(in + i));
            // clippedBits(x, kBaseBits): NaN (all ones from the shift) to +0, then clipped.
            const __m256i nan = _mm256_srai_epi32(_mm256_sub_epi32(infinity, _mm256_and_si256(x, magnitude)), 31);
            x = _mm256_min_epi32(_mm256_max_epi32(_mm256_andnot_si256(nan, x), base), one);
            const __m256i j = _mm256_sub_epi32(x, base);
            const __m256i e = _mm256_i32gather_epi32(entries, _mm256_srli_epi32(j, 16), 4);
            // The bucket's code, plus one where (j & 0xffff) >= (e & 0x1ffff): both in [0, 2^17),
            // so the signed comparison is the unsigned one; `below` is -1 where it is not so.
            const __m256i below =
                _mm256_cmpgt_epi32(_mm256_and_si256(e, entryOffsetBits), _mm256_and_si256(j, offsetBits));
            const __m256i code =
                _mm256_add_epi32(_mm256_add_epi32(_mm256_srli_epi32(e, 17), _mm256_set1_epi32(1)), below);
            // Codes in [0, 255]: packed to bytes without saturating any.
            const __m128i words = _mm_packus_epi32(_mm256_castsi256_si128(code), _mm256_extracti128_si256(code, 1));
            _mm_storel_epi64(reinterpret_cast<__m128i*>(out + i), _mm_packus_epi16(words, words));
        }
        for (; i < n; ++i) out[i] = encode(in[i]);
    }

    std::int32_t threshold(int k) const { return threshold_[k]; }

private:
    // threshold_[k]: bit pattern of the smallest float whose code is >= k; [256] is a sentinel.
    std::array<std::int32_t, 257> threshold_{};
    std::array<std::uint32_t, ((kOneBits - kBaseBits) >> 16) + 1> entry_{};
};

const SrgbTable& srgbTable() {
    static const SrgbTable table;
    return table;
}

// In double, 255 * x + 0.5 is exact for every float x, so the truncation rounds halves up exactly.
inline std::uint8_t quantiseClipped(float linear) {
    double x = std::bit_cast<float>(clippedBits(linear, 0));
    return static_cast<std::uint8_t>(static_cast<std::int32_t>(x * 255.0 + 0.5));
}

// A loop over restrict pointers, so the compiler may vectorise without alias checks.
void encodeLinear(const float* __restrict in, std::uint8_t* __restrict out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out[i] = quantiseClipped(in[i]);
}

}  // namespace

std::uint8_t srgb8FromLinear(float linear) { return srgbTable().encode(linear); }

std::array<float, 256> srgbCodeThresholds() {
    std::array<float, 256> out{};
    for (int k = 1; k < 256; ++k) out[k] = std::bit_cast<float>(srgbTable().threshold(k));
    return out;
}

std::uint8_t quantise8(float linear) { return quantiseClipped(linear); }

void encode8Bit(const float* in, std::uint8_t* out, std::size_t count, Encoding encoding) {
    if (encoding == Encoding::Srgb)
        srgbTable().encode(in, out, count);
    else
        encodeLinear(in, out, count);
}

std::vector<std::uint8_t> encode8Bit(const Image& image, Encoding encoding) {
    std::vector<std::uint8_t> out(image.rgb.size());
    encode8Bit(image.rgb.data(), out.data(), out.size(), encoding);
    return out;
}

}  // namespace raycast
