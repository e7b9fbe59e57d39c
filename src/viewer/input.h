// Input as the viewer's controls see it, whether it comes from SDL (viewer/window.h) or from a
// replay file (viewer/event_replay.h): plain data, so controls and replays are tested without a
// window.
#pragma once

namespace raycast {

enum class Button { Left, Middle, Right };

// The keys the viewer binds; anything else arrives as Other and is ignored. The fly keys come
// first, in this order: Controls indexes the keys it holds by them.
enum class Key { W, A, S, D, Q, E, R, P, F12, H, Escape, Space, Other };

struct InputEvent {
    enum class Type { ButtonDown, ButtonUp, Motion, Wheel, KeyDown, KeyUp, Quit };
    Type   type;
    Button button = Button::Left;  // ButtonDown, ButtonUp
    Key    key    = Key::Other;    // KeyDown, KeyUp
    double dx = 0, dy = 0;         // Motion: pixels moved (y down); Wheel: dy notches, positive away from the user
};

}  // namespace raycast
