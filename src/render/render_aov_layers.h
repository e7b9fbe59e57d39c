// `--aov all`: the colour and the normal, depth and object id layers in one go, for one
// multi-layer OpenEXR file (image/write_image.h).
#pragma once

#include "image/aov_layers.h"
#include "render/backend.h"
#include "render/cpu_renderer.h"
#include "render/renderer.h"

namespace raycast {

// Four renders of `view` through the backend: the colour at the view's samples, then the normal,
// depth and object index AOVs (one ray through each pixel centre), turned into the layers' units.
// options.aov is ignored; stats add up the four.
AovLayers renderAovLayers(const RenderBackend& backend, const View& view, const RenderOptions& options = {},
                          RenderStats* stats = nullptr);

// The same for rows [rowBegin, rowEnd) of the view alone, on the CPU (rowBegin a multiple of the
// tile size): one band of a poster, whose layers are those rows of renderAovLayers's.
AovLayers renderAovLayerRows(const CpuRenderer& renderer, const View& view, int rowBegin, int rowEnd,
                             const RenderOptions& options = {}, RenderStats* stats = nullptr);

// The same for the scene's own view, on the CPU with oneTBB's tile scheduler (as render() in
// render/renderer.h).
AovLayers renderAovLayers(const SceneAccel& accel, const RenderOptions& options = {}, RenderStats* stats = nullptr);

}  // namespace raycast
