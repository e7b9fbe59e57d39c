// The CPU render backend: each tile's primary rays from the camera (render/camera.h) through
// the scene's acceleration structure (accel/scene_accel.h) and the shading (render/shading.h),
// tiles handed out by a tile scheduler (render/tile_scheduler.h). Every pixel is independent of
// the others and of the thread that renders it, so any thread count gives the same bytes.
#pragma once

#include "accel/scene_accel.h"
#include "render/backend.h"
#include "render/tile_scheduler.h"

namespace raycast {

class CpuRenderer : public RenderBackend {
public:
    // Keeps references to both, which must outlive it.
    CpuRenderer(const SceneAccel& accel, TileScheduler& scheduler) : accel_(accel), scheduler_(scheduler) {}

    void renderPass(const View& view, int firstSample, int endSample, Film& film, const RenderOptions& options,
                    RenderStats* stats) const override;
    // Tile by tile straight to codes, with the float operations of Film::release() and the
    // writers', so that the bytes are those of encoding render()'s floats: for 8-bit outputs,
    // whose whole-process time is dominated on this VM by first touches of fresh memory
    // (docs/speed.md), a quarter of the memory of a float film.
    Image8 renderEncoded(const View& view, Encoding encoding, const RenderOptions& options,
                         RenderStats* stats) const override;
    // The same for rows [rowBegin, rowEnd) of the picture alone (rowBegin a multiple of the tile
    // size): one band of a poster, whose bytes are those rows of renderEncoded's.
    Image8 renderEncodedRows(const View& view, int rowBegin, int rowEnd, Encoding encoding, const RenderOptions& options,
                             RenderStats* stats) const;
    // Rows [rowBegin, rowEnd) as floats (rowBegin a multiple of the tile size): one band of a
    // float poster, whose floats are those rows of render()'s.
    Image renderRows(const View& view, int rowBegin, int rowEnd, const RenderOptions& options, RenderStats* stats) const;

private:
    template <class Store>
    void renderMeans(const View& view, int rowBegin, int rowEnd, const RenderOptions& options, RenderStats* stats,
                     Store&& store) const;
    template <class Store>
    void renderTiles(const View& view, const TileGrid& grid, int firstSample, int endSample, const RenderOptions& options,
                     RenderStats* stats, Store&& store) const;

    const SceneAccel& accel_;
    TileScheduler& scheduler_;
};

}  // namespace raycast
