// Binary PPM (netpbm "P6", maxval 255): a text header, then RGB bytes from the top row.
#include <fmt/core.h>

#include <string>
#include <vector>

#include "image/encoders.h"

namespace raycast {

void writePpm(std::FILE* out, const Rows8& rows) {
    std::string header = fmt::format("P6\n{} {}\n255\n", rows.width(), rows.height());
    writeBytes(out, header.data(), header.size());
    std::vector<std::uint8_t> scratch(static_cast<std::size_t>(rows.width()) * 3);
    for (int y = 0; y < rows.height(); ++y) writeBytes(out, rows.row(y, scratch.data()), scratch.size());
}

}  // namespace raycast
