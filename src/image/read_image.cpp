#include "image/read_image.h"

#include <png.h>

#include <fmt/core.h>

#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>
#include <utility>
#include <vector>

#include "core/error.h"
#include "image/jpeg_error.h"
#include "image/png_error.h"
#include "image/read_exr.h"
#include "image/read_stb.h"

namespace raycast {
namespace {

// A corrupt header must not make us allocate gigabytes before the data proves to be missing.
constexpr std::uint64_t kMaxPixels = std::uint64_t{1} << 26;

using Bytes = std::vector<std::uint8_t>;

Bytes readFile(const std::string& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                         &std::fclose);
    auto failure = [&](int err) {
        return Error(fmt::format("cannot read '{}': {}", path,
                                 std::error_code(err, std::generic_category()).message()));
    };
    if (!file) throw failure(errno);
    Bytes bytes;
    std::uint8_t chunk[1 << 16];
    std::size_t got;
    while ((got = std::fread(chunk, 1, sizeof chunk, file.get())) > 0)
        bytes.insert(bytes.end(), chunk, chunk + got);
    if (std::ferror(file.get())) throw failure(errno);
    return bytes;
}

void checkSize(std::uint64_t width, std::uint64_t height) {
    if (width == 0 || height == 0 || width * height > kMaxPixels)
        throw Error(fmt::format("unsupported image size {}x{}", width, height));
}

// ---- PFM -------------------------------------------------------------------------------------

bool isPfm(const Bytes& b) {
    return b.size() > 2 && b[0] == 'P' && (b[1] == 'F' || b[1] == 'f') && std::isspace(b[2]);
}

// Header: "PF" or "Pf", width, height and scale separated by white space, then exactly one white
// space character before the data; a negative scale means little-endian floats. Rows run from
// the bottom up. Values are multiplied by |scale|, as pbrt-v4's reader does.
Image decodePfm(const Bytes& b) {
    const int channels = b[1] == 'F' ? 3 : 1;
    std::size_t pos = 2;
    auto token = [&] {
        while (pos < b.size() && std::isspace(b[pos])) ++pos;
        std::size_t start = pos;
        while (pos < b.size() && !std::isspace(b[pos])) ++pos;
        return std::pair{reinterpret_cast<const char*>(b.data() + start),
                         reinterpret_cast<const char*>(b.data() + pos)};
    };
    auto number = [&](auto& value, const char* what) {
        auto [first, last] = token();
        auto [end, ec] = std::from_chars(first, last, value);
        if (ec != std::errc() || end != last || first == last)
            throw Error(fmt::format("malformed PFM header: bad {}", what));
    };
    std::uint32_t width = 0, height = 0;
    double scale = 0;
    number(width, "width");
    number(height, "height");
    number(scale, "scale");
    if (!std::isfinite(scale) || scale == 0)
        throw Error("malformed PFM header: the scale must be finite and non-zero");
    checkSize(width, height);
    if (pos >= b.size() || !std::isspace(b[pos]))
        throw Error("malformed PFM header: no white space before the data");
    ++pos;
    const std::size_t rowFloats = std::size_t{width} * channels;
    if (b.size() - pos < rowFloats * height * 4)
        throw Error(fmt::format("PFM data truncated: {}x{} needs {} bytes, the file has {}", width,
                                height, rowFloats * height * 4, b.size() - pos));

    const bool little = scale < 0;
    const float factor = static_cast<float>(std::fabs(scale));
    Image image(static_cast<int>(width), static_cast<int>(height));
    const std::uint8_t* data = b.data() + pos;
    for (std::uint32_t row = 0; row < height; ++row) {
        float* out = image.pixel(0, static_cast<int>(height - 1 - row));
        for (std::size_t i = 0; i < rowFloats; ++i, data += 4) {
            std::uint32_t bits =
                little ? data[0] | data[1] << 8 | data[2] << 16 | std::uint32_t{data[3]} << 24
                       : data[3] | data[2] << 8 | data[1] << 16 | std::uint32_t{data[0]} << 24;
            float v = std::bit_cast<float>(bits) * factor;
            if (channels == 3) {
                out[i] = v;
            } else {
                out[3 * i] = out[3 * i + 1] = out[3 * i + 2] = v;
            }
        }
    }
    return image;
}

// ---- PNG -------------------------------------------------------------------------------------

struct PngSource {
    const std::uint8_t* data = nullptr;
    std::size_t size = 0;
    std::size_t pos = 0;
};

void onRead(png_structp png, png_bytep out, png_size_t size) {
    auto* source = static_cast<PngSource*>(png_get_io_ptr(png));
    if (size > source->size - source->pos) png_error(png, "file is truncated");
    std::memcpy(out, source->data + source->pos, size);
    source->pos += size;
}

struct PngLayout {
    png_uint_32 width = 0;
    png_uint_32 height = 0;
    int bitDepth = 0;  // 8 or 16 after the transformations
};

// Each setjmp function returns false, with libpng's reason in the error text, when libpng failed
// (png_error.h). This one reads the header and asks libpng for 8- or 16-bit RGB rows without gamma
// conversion.
bool readPngLayout(png_structp png, png_infop info, PngLayout* layout) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_info(png, info);
    int colourType = png_get_color_type(png, info);
    if (colourType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (colourType == PNG_COLOR_TYPE_GRAY || colourType == PNG_COLOR_TYPE_GRAY_ALPHA) {
        png_set_expand_gray_1_2_4_to_8(png);
        png_set_gray_to_rgb(png);
    }
    png_set_strip_alpha(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    layout->width = png_get_image_width(png, info);
    layout->height = png_get_image_height(png, info);
    layout->bitDepth = png_get_bit_depth(png, info);
    return true;
}

bool readPngRows(png_structp png, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    png_read_end(png, nullptr);
    return true;
}

Image decodePng(const Bytes& bytes) {
    PngSource source;
    source.data = bytes.data();
    source.size = bytes.size();
    PngErrorText error;
    png_structp png =
        png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, onPngError, onPngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    struct Release {
        png_structp* png;
        png_infop* info;
        ~Release() { png_destroy_read_struct(png, info, nullptr); }
    } release{&png, &info};
    if (!info) throw Error("PNG decoder: out of memory");
    png_set_read_fn(png, &source, onRead);

    auto failed = [&] { return Error(fmt::format("malformed PNG: {}", error.message)); };
    PngLayout layout;
    if (!readPngLayout(png, info, &layout)) throw failed();
    checkSize(layout.width, layout.height);
    const int bytesPerSample = layout.bitDepth / 8;
    const std::size_t stride = std::size_t{layout.width} * 3 * bytesPerSample;
    if (png_get_rowbytes(png, info) != stride)
        throw Error(fmt::format("unsupported PNG layout ({} bytes a row for {} pixels)",
                                png_get_rowbytes(png, info), layout.width));
    Bytes pixels(stride * layout.height);
    std::vector<png_bytep> rows(layout.height);
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = pixels.data() + y * stride;
    if (!readPngRows(png, rows.data())) throw failed();

    Image image(static_cast<int>(layout.width), static_cast<int>(layout.height));
    if (bytesPerSample == 1) {
        for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = pixels[i] / 255.0f;
    } else {  // 16-bit samples are big-endian in PNG
        for (std::size_t i = 0; i < image.rgb.size(); ++i)
            image.rgb[i] = (pixels[2 * i] << 8 | pixels[2 * i + 1]) / 65535.0f;
    }
    return image;
}

// ---- JPEG ------------------------------------------------------------------------------------

bool isJpeg(const Bytes& b) { return b.size() > 3 && b[0] == 0xff && b[1] == 0xd8 && b[2] == 0xff; }

// The two steps that call into libjpeg, each false with error.message set when it fails; they
// hold only trivially destructible locals (jpeg_error.h).
bool startJpeg(const Bytes& bytes, jpeg_decompress_struct& info, JpegError& error) {
    if (setjmp(error.jump)) return false;
    jpeg_create_decompress(&info);
    jpeg_mem_src(&info, bytes.data(), static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&info, TRUE);
    info.out_color_space = JCS_RGB;  // grey and YCbCr alike
    jpeg_start_decompress(&info);
    return true;
}

bool readJpegRows(jpeg_decompress_struct& info, JpegError& error, JSAMPROW* rows) {
    if (setjmp(error.jump)) return false;
    while (info.output_scanline < info.output_height)
        jpeg_read_scanlines(&info, rows + info.output_scanline, info.output_height - info.output_scanline);
    jpeg_finish_decompress(&info);
    return true;
}

Image decodeJpeg(const Bytes& bytes) {
    jpeg_decompress_struct info{};
    JpegError error{};
    info.err = jpegErrorHandler(error);
    struct Release {
        jpeg_decompress_struct* info;
        ~Release() { jpeg_destroy_decompress(info); }
    } release{&info};
    auto failed = [&] { return Error(fmt::format("malformed JPEG: {}", error.message)); };
    if (!startJpeg(bytes, info, error)) throw failed();
    checkSize(info.output_width, info.output_height);
    const std::size_t stride = std::size_t{info.output_width} * 3;
    Bytes pixels(stride * info.output_height);
    std::vector<JSAMPROW> rows(info.output_height);
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = pixels.data() + y * stride;
    if (!readJpegRows(info, error, rows.data())) throw failed();
    Image image(static_cast<int>(info.output_width), static_cast<int>(info.output_height));
    for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = pixels[i] / 255.0f;
    return image;
}

}  // namespace

DecodedImage readImageFile(const std::string& path) {
    Bytes bytes = readFile(path);
    try {
        if (bytes.size() >= 8 && png_sig_cmp(bytes.data(), 0, 8) == 0) return {decodePng(bytes), false};
        if (isPfm(bytes)) return {decodePfm(bytes), true};
        if (isJpeg(bytes)) return {decodeJpeg(bytes), false};
        if (isExr(bytes.data(), bytes.size())) return {decodeExr(bytes.data(), bytes.size(), kMaxPixels), true};
        if (isPnmOrTga(bytes.data(), bytes.size())) return {decodePnmOrTga(bytes.data(), bytes.size(), kMaxPixels), false};
        throw Error("not a PNG, PFM, JPEG, EXR, TGA or PPM file");
    } catch (const Error& e) {
        throw Error(fmt::format("cannot read '{}': {}", path, e.message()));
    }
}

Image readImage(const std::string& path) { return readImageFile(path).image; }

}  // namespace raycast
