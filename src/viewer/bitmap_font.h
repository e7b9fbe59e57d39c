// A 5 x 7 pixel font for the overlay text: SDL draws no text, and a font built in needs no font
// file or SDL_ttf at run time, so the overlay looks the same on every machine (and in the
// tests' window captures). Printable ASCII only; other characters draw as '?'.
#pragma once

namespace raycast {

inline constexpr int glyphWidth  = 5;  // lit pixels per row at most
inline constexpr int glyphHeight = 7;
inline constexpr int cellWidth   = 6;  // advance: one column of space between characters
inline constexpr int cellHeight  = 9;  // line spacing

// Whether pixel (x, y) of the glyph of `c` is lit; (0, 0) is its top-left.
bool glyphPixel(char c, int x, int y);

}  // namespace raycast
