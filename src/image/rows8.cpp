#include "image/rows8.h"

#include "image/srgb.h"

namespace raycast {

const std::uint8_t* Rows8::row(int y, std::uint8_t* scratch) const {
    if (codes_) return codes_->row(y);
    encode8Bit(floats_->pixel(0, y), scratch, static_cast<std::size_t>(floats_->width) * 3, encoding_);
    return scratch;
}

}  // namespace raycast
