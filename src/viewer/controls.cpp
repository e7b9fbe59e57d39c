#include "viewer/controls.h"

#include <algorithm>

#include "viewer/orbit_camera.h"

namespace raycast {

Command Controls::handle(const InputEvent& event, CameraSettings& camera, int height, bool& moved) {
    using Type = InputEvent::Type;
    switch (event.type) {
        case Type::ButtonDown:
        case Type::ButtonUp: {
            const bool down = event.type == Type::ButtonDown;
            if (event.button == Button::Left) orbiting_ = down;
            else panning_ = down;
            return Command::None;
        }
        case Type::Motion:
            if (orbiting_) camera = orbitByDrag(camera, event.dx, event.dy);
            else if (panning_) camera = panByDrag(camera, event.dx, event.dy, height);
            else return Command::None;
            moved = true;
            return Command::None;
        case Type::Wheel:
            camera = dollyByWheel(camera, event.dy);
            moved = true;
            return Command::None;
        case Type::KeyDown:
        case Type::KeyUp: {
            const bool down = event.type == Type::KeyDown;
            const int fly = static_cast<int>(event.key) - static_cast<int>(Key::W);
            if (fly >= 0 && fly < static_cast<int>(held_.size())) {
                held_[fly] = down;
                return Command::None;
            }
            if (!down) return Command::None;
            switch (event.key) {
                case Key::R: return Command::Reset;
                case Key::P:
                case Key::F12: return Command::Screenshot;
                case Key::H: return Command::ToggleHelp;
                case Key::Space: return Command::TogglePlay;
                case Key::Escape: return Command::Quit;
                default: return Command::None;
            }
        }
        case Type::Quit: return Command::Quit;
    }
    return Command::None;
}

bool Controls::fly(double seconds, CameraSettings& camera) const {
    if (!flying()) return false;
    const auto axis = [&](Key plus, Key minus) {
        return (held_[static_cast<int>(plus)] ? 1.0 : 0.0) - (held_[static_cast<int>(minus)] ? 1.0 : 0.0);
    };
    const double step = flyLookDistancesPerSecond * seconds;
    camera = raycast::fly(camera, axis(Key::W, Key::S) * step, axis(Key::D, Key::A) * step,
                          axis(Key::E, Key::Q) * step);
    return true;
}

bool Controls::flying() const { return std::ranges::any_of(held_, [](bool held) { return held; }); }

}  // namespace raycast
