// A picture rendered in bands of rows: a poster whose codes (or float film) would not fit in
// memory in one piece. Each band is rendered in 8-bit codes and handed on (to an ImageStream,
// image/write_image.h) before the next is started, so memory holds one band. Bands start at
// multiples of the tile size, so their tiles, and so their bytes, are the one-piece render's.
#pragma once

#include <cstdint>
#include <functional>

#include "image/image.h"
#include "render/cpu_renderer.h"
#include "render/render_options.h"
#include "render/view.h"

namespace raycast {

// Rows per band so that a band of a `width`-pixel picture takes about `bandBytes` in codes: a
// multiple of the tile size, at least one row of tiles.
int bandRowsFor(int width, std::uint64_t bandBytes);

// Renders the view band by band, `bandRows` rows each (rounded up to a multiple of the tile
// size; the last band is what remains), and gives each band to `sink`, top to bottom. Throws
// Interrupted when options.cancel turns true; `stats` sums the bands' figures. The progress bar
// (options.progress) counts bands.
void renderInBands(const CpuRenderer& renderer, const View& view, Encoding encoding, const RenderOptions& options,
                   int bandRows, const std::function<void(const Image8&)>& sink, RenderStats* stats);

}  // namespace raycast
