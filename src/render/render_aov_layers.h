// `--aov all`: the colour and the normal, depth and object id layers in one go, for one
// multi-layer OpenEXR file (image/write_image.h).
#pragma once

#include <functional>

#include "image/aov_layers.h"
#include "render/renderer.h"

namespace raycast {

// Four renders through render(): the colour at the scene's samples, then the normal, depth and
// object index AOVs (one ray through each pixel centre), turned into the layers' units.
// options.aov is ignored; stats add up the four.
AovLayers renderAovLayers(const SceneAccel& accel, const RenderOptions& options = {}, RenderStats* stats = nullptr);

// The same through any renderer: `render(options, stats)` renders the picture options.aov asks
// for (the GPU renderer's, app/gpu_render.cpp).
using AovRender = std::function<Image(const RenderOptions& options, RenderStats* stats)>;
AovLayers renderAovLayers(const AovRender& render, const RenderOptions& options = {}, RenderStats* stats = nullptr);

}  // namespace raycast
