#include "render/aov.h"

#include <cmath>

namespace raycast {

Colour objectIdColour(std::uint32_t id) {
    // Golden-ratio hue steps keep neighbouring ids far apart in colour.
    const double hue = std::fmod(0.1 + id * 0.6180339887498949, 1.0) * 6.0;
    const double f = hue - std::floor(hue);
    switch (static_cast<int>(hue)) {
        case 0: return {1, f, 0.2};
        case 1: return {1 - f, 1, 0.2};
        case 2: return {0.2, 1, f};
        case 3: return {0.2, 1 - f, 1};
        case 4: return {f, 0.2, 1};
        default: return {1, 0.2, 1 - f};
    }
}

}  // namespace raycast
