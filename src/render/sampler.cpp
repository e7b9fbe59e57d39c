#include "render/sampler.h"

#include <cmath>
#include <numeric>

namespace raycast {
namespace {

// SplitMix64 finaliser (Steele, Lea and Flood 2014): a strong 64-bit hash of a counter.
std::uint64_t mix(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// Uniform double in [0, 1) from the top 53 bits of a hash.
double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

constexpr std::uint64_t seed = 0x7261796361737421ull;  // fixed: the same picture every run

}  // namespace

PixelOffset samplePosition(std::uint64_t pixel, int sample, int samplesPerPixel) {
    if (samplesPerPixel <= 1) return {0.5, 0.5};
    const std::uint64_t base = mix(pixel ^ seed);
    const double jx = unit(mix(base + 2 * static_cast<std::uint64_t>(sample)));
    const double jy = unit(mix(base + 2 * static_cast<std::uint64_t>(sample) + 1));
    const int side = static_cast<int>(std::lround(std::sqrt(samplesPerPixel)));
    if (side * side == samplesPerPixel) {
        return {(sample % side + jx) / side, (sample / side + jy) / side};
    }
    // Latin hypercube: x stratum = sample, y stratum = a per-pixel permutation of it. The
    // permutation is an affine map k -> (a k + b) mod n with a coprime to n.
    const auto n = static_cast<std::uint64_t>(samplesPerPixel);
    std::uint64_t a = (mix(base ^ 0x5bd1e995ull) % n) | 1;
    while (std::gcd(a, n) != 1) a += 2;
    const std::uint64_t b = mix(base ^ 0x1b873593ull) % n;
    const std::uint64_t ys = (a * static_cast<std::uint64_t>(sample) + b) % n;
    return {(sample + jx) / samplesPerPixel, (static_cast<double>(ys) + jy) / samplesPerPixel};
}

}  // namespace raycast
