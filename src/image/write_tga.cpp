// Uncompressed true-colour TGA (image type 2), 24 bits per pixel in BGR order. The descriptor's
// origin bit marks row 0 as the top, so rows are stored in the Image's own order.
#include <fmt/core.h>

#include <array>
#include <cstddef>
#include <vector>

#include "core/error.h"
#include "image/encoders.h"

namespace raycast {
namespace {

constexpr int kMaxSide = 65535;  // width and height are 16-bit fields

void putLe16(std::uint8_t* at, int value) {
    at[0] = static_cast<std::uint8_t>(value & 0xff);
    at[1] = static_cast<std::uint8_t>(value >> 8);
}

}  // namespace

void writeTga(std::FILE* out, const Rows8& rows) {
    if (rows.width() > kMaxSide || rows.height() > kMaxSide)
        throw Error(fmt::format("TGA cannot hold a {}x{} image (at most {} pixels a side)",
                                rows.width(), rows.height(), kMaxSide));
    std::array<std::uint8_t, 18> header{};
    header[2] = 2;  // uncompressed true-colour; no ID field, no colour map
    putLe16(&header[12], rows.width());
    putLe16(&header[14], rows.height());
    header[16] = 24;    // bits per pixel
    header[17] = 0x20;  // bit 5: origin at the top-left; no alpha bits
    writeBytes(out, header.data(), header.size());

    const std::size_t stride = static_cast<std::size_t>(rows.width()) * 3;
    std::vector<std::uint8_t> scratch(stride), bgr(stride);
    for (int y = 0; y < rows.height(); ++y) {
        const std::uint8_t* rgb = rows.row(y, scratch.data());
        for (std::size_t i = 0; i < stride; i += 3) {
            bgr[i] = rgb[i + 2];
            bgr[i + 1] = rgb[i + 1];
            bgr[i + 2] = rgb[i];
        }
        writeBytes(out, bgr.data(), stride);
    }
}

}  // namespace raycast
