#include "viewer/timeline.h"

#include <cmath>

#include <fmt/core.h>

namespace raycast {
namespace {

constexpr int barWidth = 14;  // characters; the line stays within the 50 of the overlay

}  // namespace

int frameAtPlayback(double seconds, int frames) {
    return static_cast<int>(static_cast<long long>(std::floor(seconds * playbackFps)) % frames);
}

double playbackAtFrame(int frame) { return (frame + 0.5) / playbackFps; }

std::string timelineLine(int frame, int frames, bool playing) {
    const int last = frames - 1;
    // The bar fills to the frame's place: one mark at frame 0, all of them at the last frame.
    const int filled = last > 0 ? 1 + (frame * (barWidth - 1) + last / 2) / last : barWidth;
    const std::string digits = fmt::format("{}", last);
    return fmt::format("frame {:>{}}/{} |{}{}| Space: {}", frame, digits.size(), last,
                       std::string(static_cast<std::size_t>(filled), '#'),
                       std::string(static_cast<std::size_t>(barWidth - filled), '.'), playing ? "pause" : "play");
}

}  // namespace raycast
