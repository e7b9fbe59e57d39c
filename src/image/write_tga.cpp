// Uncompressed true-colour TGA (image type 2), 24 bits per pixel in BGR order. The descriptor's
// origin bit marks row 0 as the top, so rows are stored in the Image's own order.
#include <fmt/core.h>

#include <array>
#include <cstddef>
#include <utility>

#include "core/error.h"
#include "image/encoders.h"
#include "image/srgb.h"

namespace raycast {
namespace {

constexpr int kMaxSide = 65535;  // width and height are 16-bit fields

void putLe16(std::uint8_t* at, int value) {
    at[0] = static_cast<std::uint8_t>(value & 0xff);
    at[1] = static_cast<std::uint8_t>(value >> 8);
}

}  // namespace

void writeTga(std::FILE* out, const Image& image, Encoding encoding) {
    if (image.width > kMaxSide || image.height > kMaxSide)
        throw Error(fmt::format("TGA cannot hold a {}x{} image (at most {} pixels a side)",
                                image.width, image.height, kMaxSide));
    std::array<std::uint8_t, 18> header{};
    header[2] = 2;  // uncompressed true-colour; no ID field, no colour map
    putLe16(&header[12], image.width);
    putLe16(&header[14], image.height);
    header[16] = 24;    // bits per pixel
    header[17] = 0x20;  // bit 5: origin at the top-left; no alpha bits
    writeBytes(out, header.data(), header.size());

    std::vector<std::uint8_t> bgr = encode8Bit(image, encoding);
    for (std::size_t i = 0; i < bgr.size(); i += 3) std::swap(bgr[i], bgr[i + 2]);
    writeBytes(out, bgr.data(), bgr.size());
}

}  // namespace raycast
