// Baseline JPEG (ISO/IEC 10918-1) through libjpeg-turbo's libjpeg API, which takes the picture a
// row at a time as the other 8-bit writers do (the TurboJPEG API wants the whole picture in one
// buffer). 4:2:0 chroma subsampling and the quality scale of libjpeg's cjpeg (1 to 100), the
// defaults of most image tools, so the files are what users expect to share.
#include <cstdio>
#include <vector>

#include <fmt/core.h>

#include "core/error.h"
#include "image/encoders.h"
#include "image/jpeg_error.h"

namespace raycast {
namespace {

constexpr int maxSide = JPEG_MAX_DIMENSION;  // 65500: the format's 16-bit fields, less libjpeg's margin

}  // namespace

void writeJpeg(std::FILE* out, const Rows8& rows, int quality) {
    if (rows.width() > maxSide || rows.height() > maxSide)
        throw Error(fmt::format("JPEG cannot hold a {}x{} image (at most {} pixels a side)", rows.width(), rows.height(),
                                maxSide));
    std::vector<std::uint8_t> scratch(static_cast<std::size_t>(rows.width()) * 3);
    jpeg_compress_struct info{};
    JpegError error{};
    info.err = jpegErrorHandler(error);
    if (setjmp(error.jump)) {  // libjpeg failed (jpeg_error.h); `scratch` is above, not crossed
        jpeg_destroy_compress(&info);
        throw Error(fmt::format("JPEG encoder: {}", error.message));
    }
    jpeg_create_compress(&info);
    jpeg_stdio_dest(&info, out);
    info.image_width = static_cast<JDIMENSION>(rows.width());
    info.image_height = static_cast<JDIMENSION>(rows.height());
    info.input_components = 3;
    info.in_color_space = JCS_RGB;
    jpeg_set_defaults(&info);
    jpeg_set_quality(&info, quality, TRUE);
    jpeg_start_compress(&info, TRUE);
    for (int y = 0; y < rows.height(); ++y) {
        JSAMPROW row = const_cast<JSAMPROW>(rows.row(y, scratch.data()));  // libjpeg reads, never writes, it
        jpeg_write_scanlines(&info, &row, 1);
    }
    jpeg_finish_compress(&info);
    jpeg_destroy_compress(&info);
}

}  // namespace raycast
