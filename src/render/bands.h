// A picture rendered in bands of rows: a poster whose codes (or float film) would not fit in
// memory in one piece. Each band is rendered (in 8-bit codes, floats or AOV layers, as the file
// wants) and handed on (to an ImageStream, image/write_image.h) before the next is started, so
// memory holds one band. Bands start at multiples of the tile size, so their tiles, and so their
// pixels, are the one-piece render's.
#pragma once

#include <cstdint>
#include <functional>

#include "render/render_options.h"

namespace raycast {

// Rows per band so that a band of rows of `rowBytes` bytes takes about `bandBytes`: a multiple
// of the tile size, at least one row of tiles.
int bandRowsFor(std::uint64_t rowBytes, std::uint64_t bandBytes);

// Rows [rowBegin, rowEnd) of the picture rendered with `options` and handed on; `stats` gets the
// band's figures.
using BandWork = std::function<void(int rowBegin, int rowEnd, const RenderOptions& options, RenderStats* stats)>;

// Calls `band` for the bands of `bandRows` rows (rounded up to a multiple of the tile size; the
// last band is what remains) of a picture of `height` rows, top to bottom. Throws Interrupted
// when options.cancel turns true; `stats` sums the bands' figures. The progress bar
// (options.progress) counts bands.
void renderInBands(int height, int bandRows, const RenderOptions& options, const BandWork& band, RenderStats* stats);

}  // namespace raycast
