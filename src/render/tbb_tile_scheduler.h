// The tile scheduler of one process: oneTBB's parallel_for over the tiles, in a task arena of
// the threads asked for.
#pragma once

#include "render/tile_scheduler.h"

namespace raycast {

// The cores this process may run on (its CPU affinity, as oneTBB counts them): the most worker
// threads a render uses.
int availableThreads();

class TbbTileScheduler : public TileScheduler {
public:
    void run(const TileGrid& grid, TileWork& work, const RenderOptions& options) override;
};

}  // namespace raycast
