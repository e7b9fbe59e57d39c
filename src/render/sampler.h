// Where in a pixel each sample goes, and the other stratified patterns of a sample (the lens,
// a disc light's shadow rays). One sample is the pixel centre, exactly as the notes' formula;
// several are stratified: a jittered grid when the count is a square, otherwise Latin
// hypercube (n-rooks) samples, which are stratified along both axes for any count.
// Positions depend only on the pixel, the sample index and what the pattern is for (a hash, no
// shared generator state), so the picture is the same for any thread count and tile order.
#pragma once

#include <cstdint>

namespace raycast {

struct PixelOffset {
    double x, y;  // in [0, 1) across the pixel, from its top-left corner
};

// `pixel` is the pixel's index in the image (row * width + column).
PixelOffset samplePosition(std::uint64_t pixel, int sample, int samplesPerPixel);

// Keys of the patterns: the pixel's own (the one samplePosition draws from), and one derived
// from a key for another use of the same sample (`purpose` names the use, `index` tells apart
// several of it: the light, the sample).
std::uint64_t pixelPatternKey(std::uint64_t pixel);
inline constexpr std::uint64_t lensPattern = 1;    // purpose: the lens point (index 0)
inline constexpr std::uint64_t shadowPattern = 2;  // purpose: a disc light's points (index: the
                                                   // light), then the sample (of that key)
std::uint64_t derivedPatternKey(std::uint64_t key, std::uint64_t purpose, std::uint64_t index);

// Point `k` of `n` stratified points in [0, 1)^2 of the pattern `key` (for n = 1, one jittered
// point of the whole square).
PixelOffset stratifiedPoint(std::uint64_t key, int k, int n);

// The unit square onto the unit disc, keeping strata compact and areas proportional (Shirley
// and Chiu, "A Low Distortion Map Between Disk and Square", 1997).
struct DiscPoint {
    double x, y;  // x^2 + y^2 <= 1
};
DiscPoint concentricDisc(PixelOffset square);

}  // namespace raycast
