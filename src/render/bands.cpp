#include "render/bands.h"

#include <algorithm>

#include "render/progress.h"
#include "render/tiles.h"

namespace raycast {

int bandRowsFor(int width, std::uint64_t bandBytes) {
    const std::uint64_t rowBytes = static_cast<std::uint64_t>(width) * 3;
    const std::uint64_t tileRows = std::max<std::uint64_t>(1, bandBytes / (rowBytes * TileGrid::tileSize));
    return static_cast<int>(std::min<std::uint64_t>(tileRows, 1u << 20) * TileGrid::tileSize);
}

void renderInBands(const CpuRenderer& renderer, const View& view, Encoding encoding, const RenderOptions& options,
                   int bandRows, const std::function<void(const Image8&)>& sink, RenderStats* stats) {
    constexpr int tile = TileGrid::tileSize;
    const int rows = std::max(tile, (bandRows + tile - 1) / tile * tile);
    RenderOptions bandOptions = options;
    bandOptions.progress = false;  // one bar for all the bands, not one per band
    Progress progress(static_cast<std::uint64_t>((view.height + rows - 1) / rows), options.progress);
    RenderStats total;
    for (int y = 0; y < view.height; y += rows) {
        RenderStats band;
        sink(renderer.renderEncodedRows(view, y, std::min(view.height, y + rows), encoding, bandOptions, &band));
        total.seconds += band.seconds;
        total.rays += band.rays;
        total.background += band.background;
        progress.advance(1);
    }
    if (stats) *stats = total;
}

}  // namespace raycast
