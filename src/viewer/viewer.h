// `raycast view`: the interactive viewer's main loop, tying the window, the controls, the
// refinement schedule, hot reload and replays together (docs/viewer.md).
#pragma once

#include <optional>
#include <string>

namespace raycast {

// Still pictures accumulate this many samples per pixel unless the scene asks for more or
// --spp says otherwise: enough to smooth edges, and quick enough that the notes' example at
// 640x360 is complete within a second of releasing the mouse on a loaded 2-core machine, where
// 16 samples were not (docs/viewer.md, "Benchmark").
inline constexpr int defaultStillSamples = 8;

// The largest window side `--width` and `--height` accept; a larger picture in the scene's
// Image block opens a window scaled down to it.
inline constexpr int maxWindowSide = 16384;

struct ViewerOptions {
    std::string        scene;
    std::optional<int> width, height;  // window size; default the scene's Image size
    std::optional<int> samples;        // still target; default max(Image.Samples, defaultStillSamples)
    int                threads = 0;    // 0: every core
    int                frames  = 0;    // > 0: render this many refinement steps, save, exit
    std::string        screenshot;     // where --frames and the P key save; default SCENE-view-N.png
    std::string        replay;         // replay file (viewer/event_replay.h)
    bool               stats   = false;// print fps, Mrays/s and the time to a full still
    std::string        device  = "auto";  // cpu | gpu | auto: a hardware GPU when there is one (viewer/gpu_view.h)
};

// Runs until the user quits, the replay says quit, or --frames is done. Returns the exit status:
// 0, or 2 when a replay wait timed out. Throws Error when the scene file does not exist or no
// window can be opened; errors inside the scene are shown, never thrown.
int runViewer(const ViewerOptions& options);

}  // namespace raycast
