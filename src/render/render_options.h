// What a render is asked for besides its view (render/view.h), and what it reports: shared by
// every render backend (render/backend.h) and tile scheduler (render/tile_scheduler.h).
#pragma once

#include <atomic>
#include <cstdint>

#include "core/error.h"
#include "render/aov.h"

namespace raycast {

struct RenderOptions {
    int  threads  = 0;     // worker threads; 0 uses every core, more than availableThreads() are as many
    Aov  aov      = Aov::Colour;
    bool progress = false; // draw a progress bar on stderr for renders over a second
    bool packets  = true;  // trace coherent rays 8 at a time where the scene allows (same pictures);
                           // false: every ray alone, to compare
    const std::atomic<bool>* cancel = nullptr;  // when it turns true (e.g. from a signal handler),
                                                // no further tile starts and the render throws Interrupted
};

// Thrown by a render when RenderOptions::cancel turned true; the film is then incomplete.
class Interrupted : public Error {
public:
    Interrupted() : Error("the render was interrupted") {}
};

struct RenderStats {
    double        seconds    = 0;  // wall-clock render time
    std::uint64_t rays       = 0;  // primary, shadow and reflection rays cast
    std::uint64_t background = 0;  // primary rays not cast: their tile's frustum meets nothing, so
                                   // their pixels took the background straight away
};

}  // namespace raycast
