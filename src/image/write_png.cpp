// 8-bit RGB PNG through libpng. Whole-process render time is benchmarked, so encoding favours
// speed over size: zlib level 1 and the "up" filter on every row. Measured on a 1920x1080
// render-like image with and without pixel noise: 21-32 ms and 250-740 kB, against 52-72 ms
// for level 1 with libpng's per-row filter search (about the same sizes) and 100-180 ms for its
// defaults (150-650 kB). Level 0 would take 5 ms but write 6 MB.
#include <png.h>

#include <fmt/core.h>

#include <cerrno>
#include <system_error>

#include "core/error.h"
#include "image/encoders.h"
#include "image/png_error.h"
#include "image/srgb.h"

namespace raycast {
namespace {

struct PngSink {
    std::FILE* out = nullptr;
    int writeErrno = 0;  // errno of a failed fwrite, reported in preference to libpng's text
};

void onWrite(png_structp png, png_bytep data, png_size_t size) {
    auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
    if (std::fwrite(data, 1, size, sink->out) != size) {
        sink->writeErrno = errno;
        png_error(png, "write failed");
    }
}

// Needed although a no-op: libpng's default flush would treat our io pointer as a FILE*.
// writeImage flushes the stream when it closes it.
void onFlush(png_structp) {}

// Returns false, with libpng's reason in the error text, when libpng failed (png_error.h).
// Rows are converted to 8 bits one at a time into a small buffer: a whole-image 8-bit copy
// would cost more in first-touch page faults than the conversion itself.
// `row` is allocated by the caller: nothing with a destructor may live in this frame, which
// libpng leaves by longjmp on error.
bool encodeRows(png_structp png, png_infop info, const Image& image, Encoding encoding, std::uint8_t* row) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    // Tag what the bytes mean, so viewers display linear outputs correctly too.
    if (encoding == Encoding::Srgb)
        png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    else
        png_set_gAMA_fixed(png, info, PNG_GAMMA_LINEAR);
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_write_info(png, info);
    const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
    for (int y = 0; y < image.height; ++y) {
        encode8Bit(image.pixel(0, y), row, stride, encoding);
        png_write_row(png, row);
    }
    png_write_end(png, nullptr);
    return true;
}

}  // namespace

void writePng(std::FILE* out, const Image& image, Encoding encoding) {
    PngSink sink;
    sink.out = out;
    PngErrorText error;
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, onPngError, onPngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw Error("PNG encoder: out of memory");
    }
    png_set_write_fn(png, &sink, onWrite, onFlush);
    std::vector<std::uint8_t> row(static_cast<std::size_t>(image.width) * 3);
    bool ok = encodeRows(png, info, image, encoding, row.data());
    png_destroy_write_struct(&png, &info);
    if (!ok) {
        if (sink.writeErrno != 0)
            throw Error(std::error_code(sink.writeErrno, std::generic_category()).message());
        throw Error(fmt::format("PNG encoder: {}", error.message));
    }
}

}  // namespace raycast
