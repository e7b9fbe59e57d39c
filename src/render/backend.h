// The render backend seam: a way to render passes of samples of a view into a film. The CPU
// renderer (render/cpu_renderer.h) is the first; a GPU renderer is another implementation fed
// from the same Scene. The render command and the viewer render through it.
#pragma once

#include "image/image.h"
#include "render/film.h"
#include "render/render_options.h"
#include "render/view.h"

namespace raycast {

class RenderBackend {
public:
    virtual ~RenderBackend() = default;

    // Adds samples [firstSample, endSample) of the view's pattern to every pixel of `film`, which
    // must have the view's size; film.samples grows by endSample - firstSample. A pass from
    // sample 0 starts the film afresh. Passes must come in order of their sample ranges for the
    // sums to match one render over the whole range. Throws Interrupted when options.cancel
    // turns true; `stats`, when given, receives the pass's figures.
    virtual void renderPass(const View& view, int firstSample, int endSample, Film& film, const RenderOptions& options,
                            RenderStats* stats) const = 0;

    // All of the view's samples straight in 8-bit codes: the bytes encode8Bit gives for the
    // floats of render(). This renders a film and encodes it; a backend may do better (the CPU
    // renderer encodes tile by tile, for a quarter of the memory).
    virtual Image8 renderEncoded(const View& view, Encoding encoding, const RenderOptions& options,
                                 RenderStats* stats) const;
};

// All of the view's samples as a float picture: one pass into a film.
Image render(const RenderBackend& backend, const View& view, const RenderOptions& options = {},
             RenderStats* stats = nullptr);

}  // namespace raycast
