// The tiles of a view: squares of 16 x 16 pixels in row-major order, the last column and row cut
// to the picture. A tile is the unit of work that a tile scheduler hands out (enough work per
// task, small enough to balance) and the bundle of primary rays that share one frustum
// (accel/frustum.h). Every pixel depends only on its own samples, so any order, thread or
// process gives the same picture.
#pragma once

#include <algorithm>

namespace raycast {

struct Tile {
    int index;       // in the grid's row-major order
    int x0, y0;      // its first pixel's column and row
    int x1, y1;      // one past its last

    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    int pixels() const { return width() * height(); }
};

class TileGrid {
public:
    static constexpr int tileSize = 16;
    static constexpr int maxPixels = tileSize * tileSize;  // of one tile

    // The tiles of rows [rowBegin, rowEnd) of a width x height picture (all of them by default):
    // one band of a poster rendered in bands. rowBegin must be a multiple of tileSize, so that
    // a band's tiles are those of the picture rendered in one piece.
    TileGrid(int width, int height, int rowBegin = 0, int rowEnd = -1)
        : width_(width), height_(height), rowBegin_(rowBegin), rowEnd_(rowEnd < 0 ? height : rowEnd),
          tilesX_((width + tileSize - 1) / tileSize), tilesY_((rowEnd_ - rowBegin + tileSize - 1) / tileSize) {}
    int count() const { return tilesX_ * tilesY_; }
    Tile tile(int index) const {
        const int x0 = (index % tilesX_) * tileSize, y0 = rowBegin_ + (index / tilesX_) * tileSize;
        return {index, x0, y0, std::min(x0 + tileSize, width_), std::min(y0 + tileSize, rowEnd_)};
    }
    int width() const { return width_; }
    int height() const { return height_; }
    int rowBegin() const { return rowBegin_; }
    int rowEnd() const { return rowEnd_; }

private:
    int width_, height_, rowBegin_, rowEnd_, tilesX_, tilesY_;
};

}  // namespace raycast
