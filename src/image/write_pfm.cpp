// Portable float map, colour ("PF"): a text header whose negative scale -1.0 declares
// little-endian floats, then rows from the BOTTOM up, as the format requires. Values are the
// linear floats as rendered, not clipped.
#include <fmt/core.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>

#include "image/encoders.h"

namespace raycast {

void writePfm(std::FILE* out, const Image& image) {
    std::string header = fmt::format("PF\n{} {}\n-1.0\n", image.width, image.height);
    writeBytes(out, header.data(), header.size());

    // Bytes are assembled explicitly so the file is little-endian whatever the host's order.
    const std::size_t rowFloats = static_cast<std::size_t>(image.width) * 3;
    std::vector<std::uint8_t> row(rowFloats * 4);
    for (int y = image.height - 1; y >= 0; --y) {
        const float* src = image.pixel(0, y);
        for (std::size_t i = 0; i < rowFloats; ++i) {
            auto bits = std::bit_cast<std::uint32_t>(src[i]);
            for (int b = 0; b < 4; ++b) row[i * 4 + b] = static_cast<std::uint8_t>(bits >> (8 * b));
        }
        writeBytes(out, row.data(), row.size());
    }
}

}  // namespace raycast
