#include "render/tbb_tile_scheduler.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace raycast {

int availableThreads() { return tbb::info::default_concurrency(); }

void TbbTileScheduler::run(const TileGrid& grid, TileWork& work, const RenderOptions& options) {
    // More threads than cores would only make oneTBB print a warning of its own.
    const int threads = options.threads > 0 ? std::min(options.threads, availableThreads()) : tbb::task_arena::automatic;
    tbb::task_arena arena(threads);
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, grid.count()), [&](const tbb::blocked_range<int>& range) {
            for (int index = range.begin(); index != range.end(); ++index) {
                if (options.cancel && options.cancel->load(std::memory_order_relaxed)) break;
                const Tile tile = grid.tile(index);
                Colour pixels[TileGrid::maxPixels];  // zeroed (Vec3's initialisers)
                const std::span<Colour> rendered(pixels, static_cast<std::size_t>(tile.pixels()));
                const TileCounts counts = work.render(tile, rendered);
                work.store(tile, rendered, counts);
            }
        });
    });
}

}  // namespace raycast
