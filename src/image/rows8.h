// The rows of a picture as 8-bit RGB codes, whichever form it is held in. The 8-bit writers
// ask for one row at a time, so a float image is encoded as it streams out and never copied
// whole, and an Image8 is read in place.
#pragma once

#include <cstdint>

#include "image/image.h"

namespace raycast {

class Rows8 {
public:
    Rows8(const Image& image, Encoding encoding) : floats_(&image), encoding_(encoding) {}
    explicit Rows8(const Image8& image) : codes_(&image) {}

    int width() const { return floats_ ? floats_->width : codes_->width; }
    int height() const { return floats_ ? floats_->height : codes_->height; }
    Encoding encoding() const { return floats_ ? encoding_ : codes_->encoding; }

    // Row y's width * 3 codes: in the picture itself, or encoded into `scratch`, which must
    // hold width * 3 bytes.
    const std::uint8_t* row(int y, std::uint8_t* scratch) const;

private:
    const Image*  floats_ = nullptr;
    const Image8* codes_  = nullptr;
    Encoding      encoding_ = Encoding::Srgb;
};

}  // namespace raycast
