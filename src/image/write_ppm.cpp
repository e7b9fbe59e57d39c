// Binary PPM (netpbm "P6", maxval 255): a text header, then RGB bytes from the top row.
#include <fmt/core.h>

#include <string>

#include "image/encoders.h"
#include "image/srgb.h"

namespace raycast {

void writePpm(std::FILE* out, const Image& image, Encoding encoding) {
    std::string header = fmt::format("P6\n{} {}\n255\n", image.width, image.height);
    writeBytes(out, header.data(), header.size());
    std::vector<std::uint8_t> rgb = encode8Bit(image, encoding);
    writeBytes(out, rgb.data(), rgb.size());
}

}  // namespace raycast
