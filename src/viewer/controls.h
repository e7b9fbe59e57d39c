// The viewer's controls, as a modelling-tool user expects them: input events in, camera moves
// and commands out. Window-free, so every binding is tested (tests/viewer_test.cpp).
#pragma once

#include <array>
#include <string_view>

#include "scene/scene.h"
#include "viewer/input.h"

namespace raycast {

// What an input asks of the viewer beyond moving the camera.
enum class Command { None, Reset, Screenshot, ToggleHelp, TogglePlay, Quit };

// One line per binding, for `raycast view --help` and the `H` overlay: 50 characters at most,
// the width of the overlay in a 640-pixel window.
inline constexpr std::array<std::string_view, 11> controlsHelp = {
    "left drag          orbit around LookAt",
    "right/middle drag  pan",
    "wheel              dolly to / from LookAt",
    "W A S D            fly forward, left, back, right",
    "Q E                fly down, up",
    "R                  reset to the file's camera",
    "P or F12           screenshot (PNG)",
    "H                  show / hide this help",
    "Space              play / pause the animation",
    "Esc                quit",
    "edit the file: it reloads, your camera stays",
};

class Controls {
public:
    // Applies one event: camera moves go to `camera` (`height`: the window's, for panning) and
    // `moved` is set when it changed; the command, if any, is returned.
    Command handle(const InputEvent& event, CameraSettings& camera, int height, bool& moved);

    // Flies by the keys held for `seconds`; true when the camera moved.
    bool fly(double seconds, CameraSettings& camera) const;

    // Whether a fly key is held, i.e. the camera keeps moving without further events.
    bool flying() const;

private:
    bool orbiting_ = false;   // left button held
    bool panning_  = false;   // right or middle button held
    std::array<bool, 6> held_ = {};  // W A S D Q E
};

}  // namespace raycast
