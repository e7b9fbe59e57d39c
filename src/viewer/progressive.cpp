#include "viewer/progressive.h"

#include <algorithm>
#include <cmath>

namespace raycast {

void Refinement::restart(bool moving) {
    samples_ = 0;
    moving_ = moving;
}

void Refinement::setTarget(int samples) {
    if (samples == target_) return;
    // Another target is another sample pattern (render/sampler.h): the film's samples do not carry over.
    target_ = samples;
    restart(false);
}

Step Refinement::next() const {
    if (moving_) {
        if (secondsPerSample_ <= 0) return {probeScale, 0, 1};
        // Cost goes with the pixel count, 1/scale^2 of the full picture's.
        const double scale = std::sqrt(secondsPerSample_ / movingBudget);
        // Within a few percent of the full size, render the full size: it starts the film.
        if (scale < 1.05) return {1, 0, 1};
        return {std::min(scale, maxScale), 0, 1};
    }
    const int remaining = target_ - samples_;
    int batch = 1;
    if (secondsPerSample_ > 0) batch = static_cast<int>(stillBudget / secondsPerSample_);
    batch = std::clamp(batch, 1, remaining);
    return {1, samples_, samples_ + batch};
}

void Refinement::finished(const Step& step, double seconds) {
    const int count = step.endSample - step.firstSample;
    const double perSample = seconds * step.scale * step.scale / count;
    // A running mean over the last few passes: steady against one slow frame (another process
    // took the cores), quick to follow a change of scene.
    secondsPerSample_ = secondsPerSample_ > 0 ? 0.5 * (secondsPerSample_ + perSample) : perSample;
    if (step.scale == 1) samples_ = step.endSample;
    moving_ = false;
}

}  // namespace raycast
