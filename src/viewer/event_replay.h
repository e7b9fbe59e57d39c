// Replay files: scripted input and checkpoints for tests and benchmarks (`raycast view SCENE
// --replay FILE`). One step a line; `#` starts a comment. Steps that wait are bounded by a
// timeout, so a test never hangs on a viewer that does not get there.
//
//   drag left|right|middle DX DY FRAMES   press, move DX, DY pixels in FRAMES equal moves (one
//                                         a frame), release with the last
//   wheel NOTCHES                         positive: away from the user (dolly in)
//   key NAME [FRAMES]                     w a s d q e r p f12 h escape space: held through FRAMES
//                                         frames (default 1), released on the next
//   frames N                              let N frames pass
//   still [SECONDS]                       wait until the picture is fully refined (default 30 s)
//   reload N [SECONDS]                    wait until the scene has been reloaded N times in all,
//                                         successfully or not (default 30 s)
//   screenshot PATH                       save the picture (PNG), as the P key does; PATH is the
//                                         rest of the line
//   capture PATH                          save the window as shown, overlay included
//   stats LABEL                           print fps and Mrays/s since the previous stats step
//   quit
#pragma once

#include <string>
#include <vector>

#include "viewer/input.h"

namespace raycast {

struct ReplayStep {
    enum class Kind { Drag, Wheel, Key, Frames, Still, Reload, Screenshot, Capture, Stats, Quit };
    Kind        kind    = Kind::Quit;
    int         line    = 0;    // in the replay file, for messages
    Button      button  = Button::Left;
    Key         key     = Key::Other;
    double      dx = 0, dy = 0; // drag: total pixels; wheel: dy notches
    int         count   = 1;    // frames (drag, key, frames) or reloads (reload)
    double      timeout = 30;   // seconds (still, reload)
    std::string text;           // path (screenshot, capture) or label (stats)
};

// Throws Error naming `fileName:line:column` for a malformed step.
std::vector<ReplayStep> parseReplay(const std::string& text, const std::string& fileName);
std::vector<ReplayStep> loadReplayFile(const std::string& path);

// What the viewer reports to the replay each frame.
struct ReplayState {
    double now     = 0;      // seconds since the viewer started
    bool   still   = false;  // refinement complete
    int    reloads = 0;      // reloads so far, successful or not
};

// Plays the steps frame by frame: each frame it hands back the steps to carry out now
// (screenshots, stats, quit), then the input events of this frame.
class ReplayPlayer {
public:
    explicit ReplayPlayer(std::vector<ReplayStep> steps) : steps_(std::move(steps)) {}

    struct Frame {
        std::vector<ReplayStep> actions;  // Screenshot, Capture, Stats, Quit, in order, before `events`
        std::vector<InputEvent> events;
        const ReplayStep* timedOut = nullptr;  // a wait that ran past its timeout
    };
    Frame advance(const ReplayState& state);

    bool finished() const { return next_ >= steps_.size(); }
    // Whether it waits for a reload, which no amount of rendering brings: the viewer may sleep.
    bool waitingForReload() const { return !finished() && steps_[next_].kind == ReplayStep::Kind::Reload; }

private:
    std::vector<ReplayStep> steps_;
    std::size_t next_ = 0;
    int frame_ = 0;            // frames spent in the current step
    double waitStart_ = -1;    // when the current wait began; -1 before it does
};

}  // namespace raycast
