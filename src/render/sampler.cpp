#include "render/sampler.h"

#include <cmath>
#include <numbers>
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

std::uint64_t pixelPatternKey(std::uint64_t pixel) { return mix(pixel ^ seed); }

std::uint64_t derivedPatternKey(std::uint64_t key, std::uint64_t purpose, std::uint64_t index) {
    return mix(mix(key ^ mix(purpose)) + index);
}

PixelOffset samplePosition(std::uint64_t pixel, int sample, int samplesPerPixel) {
    if (samplesPerPixel <= 1) return {0.5, 0.5};
    return stratifiedPoint(pixelPatternKey(pixel), sample, samplesPerPixel);
}

PixelOffset stratifiedPoint(std::uint64_t base, int sample, int count) {
    const double jx = unit(mix(base + 2 * static_cast<std::uint64_t>(sample)));
    const double jy = unit(mix(base + 2 * static_cast<std::uint64_t>(sample) + 1));
    const int side = static_cast<int>(std::lround(std::sqrt(count)));
    if (side * side == count) {
        return {(sample % side + jx) / side, (sample / side + jy) / side};
    }
    // Latin hypercube: x stratum = sample, y stratum = a per-pattern permutation of it. The
    // permutation is an affine map k -> (a k + b) mod n with a coprime to n.
    const auto n = static_cast<std::uint64_t>(count);
    std::uint64_t a = (mix(base ^ 0x5bd1e995ull) % n) | 1;
    while (std::gcd(a, n) != 1) a += 2;
    const std::uint64_t b = mix(base ^ 0x1b873593ull) % n;
    const std::uint64_t ys = (a * static_cast<std::uint64_t>(sample) + b) % n;
    return {(sample + jx) / count, (static_cast<double>(ys) + jy) / count};
}

DiscPoint concentricDisc(PixelOffset square) {
    const double a = 2 * square.x - 1, b = 2 * square.y - 1;
    if (a == 0 && b == 0) return {0, 0};
    constexpr double quarter = std::numbers::pi / 4;
    // The square's concentric rings onto the disc's: radius the larger coordinate, angle along it.
    const bool wide = std::fabs(a) > std::fabs(b);
    const double r = wide ? a : b;
    const double phi = wide ? quarter * (b / a) : 2 * quarter - quarter * (a / b);
    return {r * std::cos(phi), r * std::sin(phi)};
}

}  // namespace raycast
