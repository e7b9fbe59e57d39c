#include "image/read_exr.h"

#include <ImfArray.h>
#include <ImfIO.h>
#include <ImfRgbaFile.h>

#include <cstring>
#include <exception>

#include <fmt/core.h>

#include "core/error.h"

namespace raycast {
namespace {

// The file's bytes, already in memory, as the stream OpenEXR reads from.
class MemoryStream : public Imf::IStream {
public:
    MemoryStream(const std::uint8_t* data, std::size_t size) : Imf::IStream("exr"), data_(data), size_(size) {}
    bool read(char c[], int n) override {
        if (n < 0 || static_cast<std::size_t>(n) > size_ - pos_) throw Error("file is truncated");
        std::memcpy(c, data_ + pos_, static_cast<std::size_t>(n));
        pos_ += static_cast<std::size_t>(n);
        return pos_ < size_;
    }
    std::uint64_t tellg() override { return pos_; }
    void seekg(std::uint64_t pos) override {
        if (pos > size_) throw Error("file is truncated");
        pos_ = static_cast<std::size_t>(pos);
    }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

}  // namespace

Image decodeExr(const std::uint8_t* data, std::size_t size, std::uint64_t maxPixels) {
    try {
        MemoryStream stream(data, size);
        Imf::RgbaInputFile file(stream, 1);
        const Imath::Box2i window = file.dataWindow();
        const std::int64_t width = std::int64_t{window.max.x} - window.min.x + 1;
        const std::int64_t height = std::int64_t{window.max.y} - window.min.y + 1;
        if (width <= 0 || height <= 0 || static_cast<std::uint64_t>(width * height) > maxPixels)
            throw Error(fmt::format("unsupported image size {}x{}", width, height));
        Imf::Array2D<Imf::Rgba> pixels(height, width);
        // The frame buffer is addressed from the data window's corner, which need not be 0, 0.
        file.setFrameBuffer(&pixels[0][0] - window.min.x - window.min.y * width, 1, static_cast<std::size_t>(width));
        file.readPixels(window.min.y, window.max.y);
        Image image(static_cast<int>(width), static_cast<int>(height));
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const Imf::Rgba& p = pixels[y][x];
                float* out = image.pixel(x, y);
                out[0] = p.r;
                out[1] = p.g;
                out[2] = p.b;
            }
        return image;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(fmt::format("malformed EXR: {}", e.what()));
    }
}

}  // namespace raycast
