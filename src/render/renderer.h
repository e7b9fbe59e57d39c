// Rendering a whole image in one call, on the CPU with oneTBB's tile scheduler
// (render/cpu_renderer.h, render/tbb_tile_scheduler.h): what programs using the library call.
// The render command and the viewer go through the backend seam itself (render/backend.h).
#pragma once

#include "accel/scene_accel.h"
#include "image/image.h"
#include "render/backend.h"
#include "render/film.h"
#include "render/render_options.h"
#include "render/tbb_tile_scheduler.h"
#include "render/view.h"

namespace raycast {

// Renders at scene.image's width, height and samples (one sample per pixel for an AOV).
Image render(const SceneAccel& accel, const RenderOptions& options = {}, RenderStats* stats = nullptr);

// The same picture straight in 8-bit codes: the bytes encode8Bit(render(...), encoding) gives,
// for a quarter of the memory (CpuRenderer::renderEncoded).
Image8 renderEncoded(const SceneAccel& accel, Encoding encoding, const RenderOptions& options = {},
                     RenderStats* stats = nullptr);

// One pass of samples [firstSample, endSample) of `view` added to `film` (RenderBackend::renderPass).
void renderPass(const SceneAccel& accel, const View& view, int firstSample, int endSample, Film& film,
                const RenderOptions& options = {}, RenderStats* stats = nullptr);

}  // namespace raycast
