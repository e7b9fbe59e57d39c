// Frames per second and Mrays/s over the last second, for the title bar, and over a stretch
// of frames between two marks, for benchmarks (`stats` in a replay, docs/viewer.md).
#pragma once

#include <cstdint>
#include <deque>

namespace raycast {

struct FrameRecord {
    double        time;           // seconds since the viewer started, when the frame was shown
    double        renderSeconds;  // time its render pass took
    std::uint64_t rays;
    double        pixelShare = 1;  // its pixels over the full picture's: below 1 for previews
};

class FrameStats {
public:
    void add(const FrameRecord& frame) {
        recent_.push_back(frame);
        while (recent_.size() > 1 && frame.time - recent_.front().time > 1.0) recent_.pop_front();
        ++stretch_.frames;
        stretch_.renderSeconds += frame.renderSeconds;
        stretch_.rays += frame.rays;
        stretch_.pixelShare += frame.pixelShare;
        stretch_.last = frame.time;
    }

    // Over the last second: frames shown per second, and rays per second of rendering.
    double fps() const {
        if (recent_.size() < 2) return 0;
        return (recent_.size() - 1) / (recent_.back().time - recent_.front().time);
    }
    double mraysPerSecond() const {
        double seconds = 0, rays = 0;
        for (const FrameRecord& f : recent_) seconds += f.renderSeconds, rays += static_cast<double>(f.rays);
        return seconds > 0 ? rays / seconds * 1e-6 : 0;
    }

    // The frames since the last mark (or the start): count, the time from the mark to the last
    // of them, and their rays per second of rendering.
    struct Stretch {
        int           frames        = 0;
        double        start         = 0;
        double        last          = 0;
        double        renderSeconds = 0;
        std::uint64_t rays          = 0;
        double        pixelShare    = 0;  // summed over the frames
        double fps() const { return last > start ? frames / (last - start) : 0; }
        double mraysPerSecond() const { return renderSeconds > 0 ? rays / renderSeconds * 1e-6 : 0; }
        double meanPixelShare() const { return frames > 0 ? pixelShare / frames : 0; }
    };
    const Stretch& stretch() const { return stretch_; }
    void mark(double now) { stretch_ = Stretch{0, now, now, 0, 0, 0}; }

private:
    std::deque<FrameRecord> recent_;
    Stretch stretch_;
};

}  // namespace raycast
