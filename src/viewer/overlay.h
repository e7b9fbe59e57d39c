// The overlay text laid out as rectangles in window pixels: each block's dark box and its font's
// lit pixels (viewer/bitmap_font.h). Both ways of drawing the window (SDL's renderer, the GPU
// viewer's OpenGL) fill the same rectangles, so the text looks the same on either.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace raycast {

// Lines of overlay text in one corner, on a dark box so they read over any picture.
struct TextBlock {
    enum class Place { TopLeft, BottomLeft };
    Place                    place = Place::TopLeft;
    std::vector<std::string> lines;
    std::uint8_t             red = 255, green = 255, blue = 255;
};

// A filled rectangle, x and y from the window's top-left; colour as 8-bit screen codes and alpha.
// Laid out as the GPU viewer's vertex buffer reads it (src/gpu/shaders/display_overlay.glsl).
struct OverlayRect {
    std::int32_t x, y, width, height;
    std::uint8_t rgba[4];
};
static_assert(sizeof(OverlayRect) == 20);

// The blocks' rectangles in drawing order, for a window of the given size: text at twice the
// font's size where it fits, lines broken at spaces to fit the window.
std::vector<OverlayRect> layOutText(const std::vector<TextBlock>& blocks, int windowWidth, int windowHeight);

}  // namespace raycast
