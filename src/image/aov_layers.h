// What `--aov all` writes: the colour and, per pixel, what the primary ray through its centre
// hit. Plain data; render/render_aov_layers.h fills it, image/write_image.h writes it as one
// OpenEXR file.
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"

namespace raycast {

struct AovLayers {
    Image colour;                     // shaded, linear RGB, at the scene's samples per pixel
    Image normal;                     // the surface's unit normal, world space; 0 where nothing was hit
    std::vector<float> depth;         // distance from the eye along the ray; +infinity where nothing was hit
    std::vector<std::uint32_t> id;    // 1 + the object's index (object blocks in file order); 0: nothing hit
};

}  // namespace raycast
