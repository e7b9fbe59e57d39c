// Writing images to files, the format chosen by the output's extension.
#pragma once

#include <memory>
#include <string>

#include "image/aov_layers.h"
#include "image/image.h"

namespace raycast {

enum class ImageFormat { Png, Tga, Ppm, Pfm, Jpeg, Exr };

// Whether the format stores floats (PFM, EXR) rather than 8-bit codes.
bool storesFloats(ImageFormat format);

// The format for a path's extension (.png, .tga, .ppm, .pfm, .jpg or .jpeg, .exr,
// case-insensitive); throws Error naming the supported extensions otherwise.
ImageFormat formatForPath(const std::string& path);

// Fails early, before any rendering, when `path` cannot be written: unknown extension, missing
// or unwritable folder. Throws Error.
void checkWritable(const std::string& path);

// What a writer may be told besides the picture.
struct WriteOptions {
    int jpegQuality = 92;  // 1 to 100, libjpeg's scale (cjpeg -quality)
};

// Writes `image` to `path` through a temporary file in the same folder, renamed into place only
// once complete, so a failed or interrupted write never leaves a half-written file.
void writeImage(const Image& image, const std::string& path, Encoding encoding = Encoding::Srgb,
                const WriteOptions& options = {});
// The same for a picture already in 8-bit codes (its own encoding): PNG, TGA, PPM or JPEG; a
// .pfm or .exr path is an Error, since the codes cannot give back the floats.
void writeImage(const Image8& image, const std::string& path, const WriteOptions& options = {});
// The layers of `--aov all` as one multi-layer OpenEXR file; any other extension is an Error.
void writeImage(const AovLayers& layers, const std::string& path);

// What a picture holds on its way to a file: 8-bit codes (PNG, JPEG, TGA, PPM), linear floats
// (PFM, EXR) or the layers of `--aov all` (one multi-layer EXR).
enum class PictureKind { Codes, Floats, Layers };

// Whether `format` can be written band by band (ImageStream): PNG (from codes) and EXR (from
// floats or layers).
bool writesInBands(ImageFormat format);

// A picture written band by band as it is rendered (a poster larger than memory), rows top to
// bottom: the same file as writeImage of the whole picture. It goes to a temporary file beside
// `path`, renamed into place by finish() after the last row; destroyed before that (an error, an
// interrupted render), it removes what it wrote and the destination stays as it was.
class ImageStream {
public:
    // A PNG of Codes in `encoding`, or an EXR of Floats or Layers; throws Error otherwise.
    ImageStream(const std::string& path, int width, int height, PictureKind kind, Encoding encoding = Encoding::Srgb);
    ~ImageStream();
    ImageStream(const ImageStream&) = delete;
    ImageStream& operator=(const ImageStream&) = delete;

    // The next rows of the picture, as wide as it, in the stream's kind.
    void write(const Image8& rows);
    void write(const Image& rows);
    void write(const AovLayers& rows);
    void finish();  // after every row has been written

private:
    template <class Band>
    void writeBand(const Band& band, int width, int height, PictureKind kind);

    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace raycast
