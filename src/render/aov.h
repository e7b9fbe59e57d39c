// The debugging and testing channels a render can write instead of colour (--aov): what each
// holds, so that every backend writes the same values.
#pragma once

#include <cstdint>

#include "core/vec.h"

namespace raycast {

// What to write into the pixels: shaded colour, or a debugging / testing channel (an AOV,
// "arbitrary output variable"). AOVs use one ray through each pixel centre.
enum class Aov {
    Colour,
    Normal,  // (N + 1) / 2 of the surface's own normal; background 0
    Depth,   // distance from the eye to the primary hit; background 0 (use a PFM output)
    Id,      // a distinct colour per object (objectIdColour); background 0
    ObjectIndex,  // 1 + the object's index in every channel (exact in float: maxObjects < 2^24); background 0
};

// The colour --aov id gives object `id`: a hash spread over hues, never black.
Colour objectIdColour(std::uint32_t id);

}  // namespace raycast
