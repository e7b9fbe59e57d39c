#include "render/bands.h"

#include <algorithm>

#include "render/progress.h"
#include "render/tiles.h"

namespace raycast {

int bandRowsFor(std::uint64_t rowBytes, std::uint64_t bandBytes) {
    const std::uint64_t tileRows = std::max<std::uint64_t>(1, bandBytes / (rowBytes * TileGrid::tileSize));
    return static_cast<int>(std::min<std::uint64_t>(tileRows, 1u << 20) * TileGrid::tileSize);
}

void renderInBands(int height, int bandRows, const RenderOptions& options, const BandWork& band, RenderStats* stats) {
    constexpr int tile = TileGrid::tileSize;
    const int rows = std::max(tile, (bandRows + tile - 1) / tile * tile);
    RenderOptions bandOptions = options;
    bandOptions.progress = false;  // one bar for all the bands, not one per band
    Progress progress(static_cast<std::uint64_t>((height + rows - 1) / rows), options.progress);
    RenderStats total;
    for (int y = 0; y < height; y += rows) {
        RenderStats figures;
        band(y, std::min(height, y + rows), bandOptions, &figures);
        total.seconds += figures.seconds;
        total.rays += figures.rays;
        total.background += figures.background;
        progress.advance(1);
    }
    if (stats) *stats = total;
}

}  // namespace raycast
