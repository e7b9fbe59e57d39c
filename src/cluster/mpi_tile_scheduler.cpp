#include "cluster/mpi_tile_scheduler.h"

#include <algorithm>
#include <cstring>
#include <numeric>

#include "cluster/item_dealer.h"
#include "cluster/mpi_session.h"
#include "render/tbb_tile_scheduler.h"

namespace raycast {
namespace {

// A tile's result as it travels: its counts, then its pixels' sums.
class DealtTiles : public DealtWork {
public:
    DealtTiles(const TileGrid& grid, TileWork& work) : grid_(grid), work_(work) {}

    void produce(int item, std::vector<std::byte>& result) const override {
        const Tile tile = grid_.tile(item);
        Colour pixels[TileGrid::maxPixels];  // zeroed (Vec3's initialisers)
        const std::size_t n = static_cast<std::size_t>(tile.pixels());
        const TileCounts counts = work_.render(tile, std::span(pixels, n));
        const std::size_t at = result.size();
        result.resize(at + sizeof counts + n * sizeof(Colour));
        std::memcpy(result.data() + at, &counts, sizeof counts);
        std::memcpy(result.data() + at + sizeof counts, pixels, n * sizeof(Colour));
    }

    void consume(int item, std::span<const std::byte> result) override {
        const Tile tile = grid_.tile(item);
        TileCounts counts;
        Colour pixels[TileGrid::maxPixels];
        const std::size_t n = static_cast<std::size_t>(tile.pixels());
        std::memcpy(&counts, result.data(), sizeof counts);
        std::memcpy(pixels, result.data() + sizeof counts, n * sizeof(Colour));
        work_.store(tile, std::span<const Colour>(pixels, n), counts);
    }

private:
    const TileGrid& grid_;
    TileWork& work_;
};

}  // namespace

void MpiTileScheduler::run(const TileGrid& grid, TileWork& work, const RenderOptions& options) {
    if (session_.size() == 1) {  // nothing to deal: the one-process scheduler, at its speed
        TbbTileScheduler().run(grid, work, options);
        return;
    }
    const int slots = options.threads > 0 ? std::min(options.threads, availableThreads()) : availableThreads();
    std::vector<int> tiles(static_cast<std::size_t>(grid.count()));
    std::iota(tiles.begin(), tiles.end(), 0);
    DealtTiles dealt(grid, work);
    dealItems(session_, tiles, slots, ItemGrain::Fine, dealt, options.cancel);
}

}  // namespace raycast
