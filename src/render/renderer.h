// Rendering a whole image: tiles on oneTBB's scheduler, every pixel independent of the others
// and of the thread that renders it, so any thread count gives the same bytes.
#pragma once

#include <cstdint>

#include "accel/scene_accel.h"
#include "image/image.h"

namespace raycast {

// What to write into the pixels: shaded colour, or a debugging / testing channel (an AOV,
// "arbitrary output variable"). AOVs use one ray through each pixel centre.
enum class Aov {
    Colour,
    Normal,  // (N + 1) / 2 of the surface's own normal; background 0
    Depth,   // distance from the eye to the primary hit; background 0 (use a PFM output)
    Id,      // a distinct colour per object (objectIdColour); background 0
};

struct RenderOptions {
    int  threads  = 0;     // worker threads; 0 uses every core
    Aov  aov      = Aov::Colour;
    bool progress = false; // draw a progress bar on stderr for renders over a second
};

struct RenderStats {
    double        seconds = 0;  // wall-clock render time
    std::uint64_t rays    = 0;  // primary, shadow and reflection rays cast
};

// Renders at scene.image's width, height and samples.
Image render(const SceneAccel& accel, const RenderOptions& options = {}, RenderStats* stats = nullptr);

// The colour --aov id gives object `id`: a hash spread over hues, never black.
Colour objectIdColour(std::uint32_t id);

}  // namespace raycast
