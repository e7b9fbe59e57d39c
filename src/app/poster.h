// A poster: one PNG or EXR picture larger than a band, rendered on the CPU band by band
// (render/bands.h) and streamed to the file as the bands come (image/write_image.h's
// ImageStream), so memory holds a band, not the picture. The file's bytes are those of the
// picture rendered in one piece.
#pragma once

#include <cstdint>
#include <string>

#include "image/image.h"
#include "image/write_image.h"
#include "render/cpu_renderer.h"
#include "render/render_options.h"
#include "render/view.h"
#include "scene/limits.h"
#include "scene/scene.h"

namespace raycast {

// What a pixel of a picture of `kind` costs in memory (scene/limits.h).
const PixelCost& pixelCostOf(PictureKind kind);

// Rows per band of a picture of `image`'s size when `spare` bytes of the memory bound are left:
// bands of at most 64 MiB as rendered, smaller where the bound is tighter (bandedPictureBytes). 0
// when the picture fits in one band: it is rendered whole.
int posterBandRows(const ImageSettings& image, const PixelCost& cost, std::uint64_t spare);

// Renders `view` in bands of `bandRows` rows, as `kind` (codes in `encoding`, floats or AOV
// layers), and writes them to `path` (a PNG of codes or an EXR) through a temporary file renamed
// into place after the last band. Throws Interrupted when options.cancel turns true, also after
// the last band, and the destination stays as it was. Returns the bands' figures summed.
RenderStats renderPoster(const CpuRenderer& renderer, const View& view, PictureKind kind, Encoding encoding,
                         const RenderOptions& options, int bandRows, const std::string& path);

}  // namespace raycast
