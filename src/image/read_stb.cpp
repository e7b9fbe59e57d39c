// stb_image rather than hand-written readers: it is packaged by Debian, already handles every
// TGA variant (uncompressed and run-length, true-colour, grey and colour-mapped, either origin)
// and 8- and 16-bit PNM, and restricting it to those two formats keeps the rest out.
#include "image/read_stb.h"

#include <fmt/core.h>

#include <algorithm>
#include <memory>

#include "core/error.h"

#define STBI_ONLY_TGA
#define STBI_ONLY_PNM
#define STBI_NO_STDIO
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#endif
#include <stb/stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace raycast {
namespace {

bool isPnm(const std::uint8_t* b, std::size_t size) {
    return size >= 3 && b[0] == 'P' && (b[1] == '5' || b[1] == '6') &&
           (b[2] == ' ' || b[2] == '\t' || b[2] == '\n' || b[2] == '\r');
}

// The size a PNM or TGA file's header promises, in bytes, or 0 when the file holds fewer: stb_image
// reads past the end of the data as zeros, which would make a truncated file a picture half black.
// For a PNM the maxval too, since stb_image returns the codes as stored whatever the maxval (it only
// tells 8 from 16 bits by it).
struct Layout {
    bool complete = false;
    unsigned maxval = 255;
};

Layout pnmLayout(const std::uint8_t* b, std::size_t size) {
    std::size_t pos = 2;
    std::uint64_t fields[3] = {};
    for (std::uint64_t& value : fields) {
        for (;;) {  // white space and comments
            while (pos < size && (b[pos] == ' ' || (b[pos] >= '\t' && b[pos] <= '\r'))) ++pos;
            if (pos < size && b[pos] == '#')
                while (pos < size && b[pos] != '\n') ++pos;
            else
                break;
        }
        while (pos < size && b[pos] >= '0' && b[pos] <= '9' && value <= 1u << 30) value = 10 * value + (b[pos++] - '0');
    }
    const std::uint64_t channels = b[1] == '6' ? 3 : 1, bytes = fields[2] > 255 ? 2 : 1;
    const std::uint64_t need = pos + 1 + fields[0] * fields[1] * channels * bytes;
    return {fields[2] >= 1 && fields[2] <= 65535 && need <= size, static_cast<unsigned>(fields[2])};
}

// Truevision TGA 2.0: an 18-byte header, an ID field, a colour map, then the pixels, raw or as
// run-length packets (a count byte, then one pixel repeated or that many raw pixels).
Layout tgaLayout(const std::uint8_t* b, std::size_t size) {
    const auto le16 = [&](std::size_t at) { return std::size_t{b[at]} | std::size_t{b[at + 1]} << 8; };
    std::size_t pos = 18 + b[0] + (b[1] ? le16(5) * ((b[7] + 7) / 8) : 0);
    const std::size_t pixelBytes = (b[16] + 7) / 8, pixels = le16(12) * le16(14);
    if (b[2] < 9) return {pos + pixels * pixelBytes <= size};
    for (std::size_t done = 0; done < pixels;) {
        if (pos >= size) return {};
        const std::uint8_t packet = b[pos++];
        const std::size_t count = (packet & 0x7f) + 1;
        pos += (packet & 0x80 ? 1 : count) * pixelBytes;
        done += count;
    }
    return {pos <= size};
}

}  // namespace

bool isPnmOrTga(const std::uint8_t* b, std::size_t size) {
    if (isPnm(b, size)) return true;
    // TGA (Truevision TGA 2.0 specification): byte 1 the colour-map type (0 or 1), byte 2 the
    // image type (1-3 uncompressed, 9-11 run-length), byte 16 the bits per pixel.
    if (size < 18 || b[1] > 1) return false;
    const std::uint8_t type = b[2], depth = b[16];
    const bool knownType = (type >= 1 && type <= 3) || (type >= 9 && type <= 11);
    return knownType && (depth == 8 || depth == 15 || depth == 16 || depth == 24 || depth == 32);
}

Image decodePnmOrTga(const std::uint8_t* data, std::size_t size, std::uint64_t maxPixels) {
    const int length = static_cast<int>(std::min<std::size_t>(size, std::size_t{1} << 30));
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(data, length, &width, &height, &channels))
        throw Error(fmt::format("malformed TGA or PPM: {}", stbi_failure_reason()));
    if (width <= 0 || height <= 0 || std::uint64_t(width) * std::uint64_t(height) > maxPixels)
        throw Error(fmt::format("unsupported image size {}x{}", width, height));
    const Layout layout = isPnm(data, size) ? pnmLayout(data, size) : tgaLayout(data, size);
    if (!layout.complete) throw Error("malformed TGA or PPM: the file is shorter than its header says");
    const bool wide = stbi_is_16_bit_from_memory(data, length);
    std::unique_ptr<void, void (*)(void*)> pixels(
        wide ? static_cast<void*>(stbi_load_16_from_memory(data, length, &width, &height, &channels, 3))
             : static_cast<void*>(stbi_load_from_memory(data, length, &width, &height, &channels, 3)),
        stbi_image_free);
    if (!pixels) throw Error(fmt::format("malformed TGA or PPM: {}", stbi_failure_reason()));
    const float scale = 1.0f / static_cast<float>(layout.maxval);
    Image image(width, height);
    if (wide) {
        const auto* codes = static_cast<const std::uint16_t*>(pixels.get());
        for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = std::min(codes[i] * scale, 1.0f);
    } else {
        const auto* codes = static_cast<const std::uint8_t*>(pixels.get());
        for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = std::min(codes[i] * scale, 1.0f);
    }
    return image;
}

}  // namespace raycast
