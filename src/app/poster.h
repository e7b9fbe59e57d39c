// A poster: one PNG picture larger than a band of 8-bit codes, rendered on the CPU band by band
// (render/bands.h) and streamed to the file as the bands come (image/write_image.h's
// ImageStream), so memory holds a band, not the picture. The bytes are those of the picture
// rendered in one piece.
#pragma once

#include <cstdint>
#include <string>

#include "image/image.h"
#include "render/cpu_renderer.h"
#include "render/render_options.h"
#include "render/view.h"
#include "scene/scene.h"

namespace raycast {

// Rows per band of a PNG of `image`'s size when `spare` bytes of the memory bound are left:
// bands of at most 64 MiB of codes, smaller where the bound is tighter (scene/limits.h,
// bandedPictureBytes). 0 when the picture fits in one band: it is rendered whole.
int posterBandRows(const ImageSettings& image, std::uint64_t spare);

// Renders `view` in bands of `bandRows` rows and writes them to `path` through a temporary file
// renamed into place after the last band. Throws Interrupted when options.cancel turns true, also
// after the last band, and the destination stays as it was. Returns the bands' figures summed.
RenderStats renderPoster(const CpuRenderer& renderer, const View& view, Encoding encoding, const RenderOptions& options,
                         int bandRows, const std::string& path);

}  // namespace raycast
