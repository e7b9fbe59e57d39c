// The tile scheduler seam: who renders which tile of a pass, on which thread (or process), and
// where the results are put together. A render backend that works tile by tile (the CPU
// renderer, render/cpu_renderer.h) describes a pass as a TileWork; a TileScheduler runs it.
// oneTBB's is the first (render/tbb_tile_scheduler.h); an MPI scheduler can render tiles on
// other ranks and store them on the one that assembles the picture, without touching the
// renderer.
#pragma once

#include <cstdint>
#include <span>

#include "core/vec.h"
#include "render/render_options.h"
#include "render/tiles.h"

namespace raycast {

// What rendering a tile counted, for RenderStats.
struct TileCounts {
    std::uint64_t rays       = 0;  // rays cast
    std::uint64_t background = 0;  // primary rays not cast (RenderStats::background)
};

// One pass of tiles.
class TileWork {
public:
    virtual ~TileWork() = default;
    // Adds to the tile's pixels, row by row (tile.width() per row; they come zeroed), the sums
    // of the pass's samples of each. Thread-safe: any thread or process may render any tile.
    virtual TileCounts render(const Tile& tile, std::span<Colour> pixels) const = 0;
    // Takes a rendered tile into the pass's result, where the picture is assembled. Distinct
    // tiles may be stored at once from several threads.
    virtual void store(const Tile& tile, std::span<const Colour> pixels, const TileCounts& counts) = 0;
};

class TileScheduler {
public:
    virtual ~TileScheduler() = default;
    // Renders (into zeroed pixels) and stores every tile of `grid` once. Stops starting tiles
    // once options.cancel turns true (the tiles then missing are the caller's to report);
    // options.threads is the most threads it may use (0: every core).
    virtual void run(const TileGrid& grid, TileWork& work, const RenderOptions& options) = 0;
};

}  // namespace raycast
