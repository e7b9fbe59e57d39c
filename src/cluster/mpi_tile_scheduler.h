// The tile scheduler of an MPI job: a pass's tiles dealt dynamically to the ranks (each renders
// with its threads), every tile stored on rank 0, where the picture is assembled. The tiles'
// sums travel as the doubles they were rendered in, so the picture on rank 0 has the bytes of a
// one-process render, at any number of ranks and threads. Every rank runs the same pass.
#pragma once

#include "render/tile_scheduler.h"

namespace raycast {

class MpiSession;

class MpiTileScheduler : public TileScheduler {
public:
    explicit MpiTileScheduler(const MpiSession& session) : session_(session) {}  // keeps a reference
    // On rank 0 the work's tiles are all stored; on the others none is.
    void run(const TileGrid& grid, TileWork& work, const RenderOptions& options) override;

private:
    const MpiSession& session_;
};

}  // namespace raycast
