#include "viewer/overlay.h"

#include <algorithm>

#include "viewer/bitmap_font.h"

namespace raycast {
namespace {

// Breaks a line at spaces (or anywhere, for a long path) so that it fits `columns` characters.
std::vector<std::string> wrap(const std::string& line, int columns) {
    std::vector<std::string> out;
    std::string rest = line;
    while (static_cast<int>(rest.size()) > columns) {
        std::size_t cut = rest.rfind(' ', columns);
        if (cut == std::string::npos || cut == 0) cut = columns;
        out.push_back(rest.substr(0, cut));
        rest = rest.substr(rest[cut] == ' ' ? cut + 1 : cut);
    }
    out.push_back(rest);
    return out;
}

void layOut(const TextBlock& block, int width, int height, int scale, std::vector<OverlayRect>& out) {
    if (block.lines.empty()) return;
    const int margin = 4 * scale;
    const int columns = std::max(8, (width - 2 * margin) / (cellWidth * scale));
    std::vector<std::string> lines;
    for (const std::string& line : block.lines)
        for (std::string& part : wrap(line, columns)) lines.push_back(std::move(part));

    int longest = 0;
    for (const std::string& line : lines) longest = std::max(longest, static_cast<int>(line.size()));
    const int boxWidth = longest * cellWidth * scale + 2 * margin;
    const int boxHeight = static_cast<int>(lines.size()) * cellHeight * scale + 2 * margin;
    const int top = block.place == TextBlock::Place::TopLeft ? 0 : height - boxHeight;
    out.push_back({0, top, boxWidth, boxHeight, {0, 0, 0, 170}});
    for (std::size_t row = 0; row < lines.size(); ++row) {
        const int y0 = top + margin + static_cast<int>(row) * cellHeight * scale;
        for (std::size_t column = 0; column < lines[row].size(); ++column) {
            const int x0 = margin + static_cast<int>(column) * cellWidth * scale;
            for (int y = 0; y < glyphHeight; ++y)
                for (int x = 0; x < glyphWidth; ++x)
                    if (glyphPixel(lines[row][column], x, y))
                        out.push_back({x0 + x * scale, y0 + y * scale, scale, scale, {block.red, block.green, block.blue, 255}});
        }
    }
}

}  // namespace

std::vector<OverlayRect> layOutText(const std::vector<TextBlock>& blocks, int width, int height) {
    const int scale = width >= 480 ? 2 : 1;
    std::vector<OverlayRect> out;
    for (const TextBlock& block : blocks) layOut(block, width, height, scale, out);
    return out;
}

}  // namespace raycast
