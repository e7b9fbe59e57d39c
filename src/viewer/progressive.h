// The refinement schedule of the viewer: what to render next so that the picture answers the
// mouse at once and then converges to the full-quality still.
//
//   camera moving: one frame per event batch, at the resolution that fits the frame budget: a
//                  preview 1/scale of each side (scale >= 1, any real number, so the picture
//                  shrinks smoothly with the scene's cost), one sample at each pixel centre;
//                  scale 1 when the scene is cheap, and then the frame is the film's first sample;
//   camera still:  full-resolution passes of the target sample pattern, each adding as many
//                  samples as fit the pass budget, accumulated in one Film (render/film.h)
//                  until it holds the target count: that picture is `raycast render` at that
//                  sample count (to float rounding of the per-pass sums).
//
// Costs are measured, not guessed: each finished pass updates the estimated time of one
// full-resolution sample per pixel.
#pragma once

namespace raycast {

struct Step {
    double scale    = 1;  // 1: full resolution, into the film; s > 1: a preview 1/s of each side
    int firstSample = 0;  // the film pass adds samples [firstSample, endSample) of the target
    int endSample   = 1;  // pattern; a preview is one pixel-centre sample
};

class Refinement {
public:
    // Seconds a moving frame may render. Uploading and drawing take a few milliseconds more
    // (docs/speed.md), and on a shared machine a frame often renders twice as
    // slowly as the last one did: the margin keeps such frames inside 1/30 s.
    static constexpr double movingBudget = 1.0 / 70;
    static constexpr double stillBudget  = 1.0 / 15;  // seconds a still pass may render: short
                                                      // enough that a new drag is answered at once
    static constexpr double maxScale     = 16;
    static constexpr double probeScale   = 4;   // while the cost is unknown: any viewable scene
                                                // renders a sixteenth of its pixels quickly

    explicit Refinement(int targetSamples) : target_(targetSamples) {}

    // The picture is stale (camera, scene, size or target changed): the film starts over;
    // `moving` says whether it is the camera moving now, which asks for a quick frame.
    void restart(bool moving);
    void setTarget(int samples);

    Step next() const;                            // what to render now; not called once done()
    void finished(const Step& step, double seconds);  // a step was rendered in `seconds`

    bool done() const { return !moving_ && samples_ >= target_; }
    int samples() const { return samples_; }      // samples per pixel in the film
    int target() const { return target_; }

private:
    int target_;
    int samples_ = 0;
    bool moving_ = false;
    double secondsPerSample_ = 0;  // one full-resolution sample per pixel; 0 until measured
};

}  // namespace raycast
