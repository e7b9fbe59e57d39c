#include "image/write_image.h"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/core.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <random>
#include <optional>
#include <system_error>
#include <type_traits>

#include "core/error.h"
#include "image/encoders.h"

namespace fs = std::filesystem;

namespace raycast {
namespace {

struct FormatName {
    const char* extension;  // lower case, with the dot
    ImageFormat format;
};
constexpr FormatName kFormats[] = {
    {".png", ImageFormat::Png},
    {".tga", ImageFormat::Tga},
    {".ppm", ImageFormat::Ppm},
    {".pfm", ImageFormat::Pfm},
    {".jpg", ImageFormat::Jpeg},
    {".jpeg", ImageFormat::Jpeg},
    {".exr", ImageFormat::Exr},
};
constexpr const char* kSupported = ".png, .tga, .ppm, .pfm, .jpg, .exr";

// std::error_code's text is strerror's, without strerror's shared buffer.
std::string describe(int err) { return std::error_code(err, std::generic_category()).message(); }

fs::path folderOf(const std::string& path) {
    fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

// A hidden temporary beside the destination (".name.tmp.XXXXXX"): the same folder, hence the
// same file system, so rename() replaces the destination atomically. Removed on destruction
// unless committed. Opened with O_EXCL and mode 0666 rather than by mkstemp, whose 0600 would
// leave the image unreadable to others; the umask applies as for any new file.
class TempFile {
public:
    explicit TempFile(const std::string& destination) {
        const fs::path folder = folderOf(destination);
        const std::string name = fs::path(destination).filename().string();
        std::random_device entropy;
        std::uniform_int_distribution<int> pick(0, 35);
        constexpr int kAttempts = 100;
        for (int attempt = 0; attempt < kAttempts; ++attempt) {
            std::string suffix(6, '0');
            for (char& c : suffix) {
                int d = pick(entropy);
                c = static_cast<char>(d < 10 ? '0' + d : 'a' + d - 10);
            }
            path_ = (folder / fmt::format(".{}.tmp.{}", name, suffix)).string();
            int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (fd < 0 && errno == EEXIST) continue;
            if (fd < 0) throw Error(describe(errno));
            file_ = ::fdopen(fd, "wb");
            if (!file_) {
                int err = errno;
                ::close(fd);
                ::unlink(path_.c_str());
                throw Error(describe(err));
            }
            return;
        }
        throw Error("could not create a temporary file beside it");
    }

    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;

    ~TempFile() {
        if (file_) std::fclose(file_);
        if (!committed_) ::unlink(path_.c_str());
    }

    std::FILE* stream() const { return file_; }

    // Completes the file and renames it into place; throws Error with the reason otherwise.
    void commit(const std::string& destination) {
        int err = 0;
        if (std::fflush(file_) != 0) err = errno;
        if (std::fclose(file_) != 0 && err == 0) err = errno;
        file_ = nullptr;
        if (err != 0) throw Error(describe(err));
        if (std::rename(path_.c_str(), destination.c_str()) != 0) throw Error(describe(errno));
        committed_ = true;
    }

private:
    std::string path_;
    std::FILE* file_ = nullptr;
    bool committed_ = false;
};

}  // namespace

void writeBytes(std::FILE* out, const void* data, std::size_t size) {
    if (std::fwrite(data, 1, size, out) != size) throw Error(describe(errno));
}

bool storesFloats(ImageFormat format) { return format == ImageFormat::Pfm || format == ImageFormat::Exr; }

ImageFormat formatForPath(const std::string& path) {
    std::string extension = fs::path(path).extension().string();
    if (extension.empty())
        throw Error(fmt::format("'{}' has no extension to choose an image format; supported: {}",
                                path, kSupported));
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const FormatName& f : kFormats)
        if (extension == f.extension) return f.format;
    throw Error(fmt::format("'{}': unsupported image format '{}'; supported: {}", path,
                            fs::path(path).extension().string(), kSupported));
}

void checkWritable(const std::string& path) {
    formatForPath(path);
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw Error(fmt::format("cannot write '{}': it is a directory", path));
    fs::path folder = folderOf(path);
    if (!fs::exists(folder, ec))
        throw Error(
            fmt::format("cannot write '{}': folder '{}' does not exist", path, folder.string()));
    if (!fs::is_directory(folder, ec))
        throw Error(fmt::format("cannot write '{}': '{}' is not a folder", path, folder.string()));
    if (::access(folder.c_str(), W_OK) != 0)
        throw Error(fmt::format("cannot write '{}': folder '{}': {}", path, folder.string(),
                                describe(errno)));
}

namespace {

// Runs `step`, naming the path in the message of any Error it throws.
template <class Step>
void orCannotWrite(const std::string& path, Step&& step) {
    try {
        step();
    } catch (const Error& e) {
        throw Error(fmt::format("cannot write '{}': {}", path, e.message()));
    }
}

// Writes a width x height picture of `values` channel values through a temporary file:
// `encode` fills it, then it is renamed into place.
template <class Encode>
void writeThroughTemp(const std::string& path, int width, int height, std::size_t values, Encode&& encode) {
    if (width <= 0 || height <= 0 || values != static_cast<std::size_t>(width) * height * 3)
        throw Error(fmt::format("cannot write '{}': the image is empty or malformed ({}x{})", path, width, height));
    orCannotWrite(path, [&] {
        TempFile temp(path);
        encode(temp.stream());
        temp.commit(path);
    });
}

void write8Bit(std::FILE* out, ImageFormat format, const Rows8& rows, const WriteOptions& options) {
    switch (format) {
        case ImageFormat::Png: writePng(out, rows); break;
        case ImageFormat::Tga: writeTga(out, rows); break;
        case ImageFormat::Ppm: writePpm(out, rows); break;
        case ImageFormat::Jpeg: writeJpeg(out, rows, options.jpegQuality); break;
        case ImageFormat::Pfm:
        case ImageFormat::Exr: break;  // never 8-bit
    }
}

}  // namespace

void writeImage(const Image& image, const std::string& path, Encoding encoding, const WriteOptions& options) {
    const ImageFormat format = formatForPath(path);
    writeThroughTemp(path, image.width, image.height, image.rgb.size(),
                     [&](std::FILE* out) {
                         if (format == ImageFormat::Pfm)
                             writePfm(out, image);
                         else if (format == ImageFormat::Exr)
                             writeExr(out, image);
                         else
                             write8Bit(out, format, Rows8(image, encoding), options);
                     });
}

void writeImage(const Image8& image, const std::string& path, const WriteOptions& options) {
    const ImageFormat format = formatForPath(path);
    if (storesFloats(format))
        throw Error(fmt::format("cannot write '{}': {} stores floats, and this picture holds 8-bit codes", path,
                                format == ImageFormat::Pfm ? "PFM" : "EXR"));
    writeThroughTemp(path, image.width, image.height, image.rgb.size(),
                     [&](std::FILE* out) { write8Bit(out, format, Rows8(image), options); });
}

void writeImage(const AovLayers& layers, const std::string& path) {
    if (formatForPath(path) != ImageFormat::Exr)
        throw Error(fmt::format("cannot write '{}': all the AOV layers go into one OpenEXR file (.exr)", path));
    const Image& c = layers.colour;
    // Layers of other sizes than the colour's are ExrStream's Error, and the temporary file goes.
    writeThroughTemp(path, c.width, c.height, c.rgb.size(), [&](std::FILE* out) { writeExr(out, layers); });
}

bool writesInBands(ImageFormat format) { return format == ImageFormat::Png || format == ImageFormat::Exr; }

struct ImageStream::State {
    State(const std::string& path, int width, int height, PictureKind kind, Encoding encoding)
        : path(path), kind(kind), temp(path), width(width), height(height) {
        if (kind == PictureKind::Codes)
            png.emplace(temp.stream(), width, height, encoding);
        else
            exr.emplace(temp.stream(), width, height, kind == PictureKind::Layers);
    }
    std::string path;
    PictureKind kind;
    TempFile    temp;  // declared before the encoders, so destroyed after them
    std::optional<PngStream> png;
    std::optional<ExrStream> exr;
    int         width, height, rows = 0;
};

ImageStream::ImageStream(const std::string& path, int width, int height, PictureKind kind, Encoding encoding) {
    const ImageFormat format = formatForPath(path);
    if (!writesInBands(format) || (format == ImageFormat::Png) != (kind == PictureKind::Codes))
        throw Error(fmt::format("cannot write '{}' band by band: only PNG (of 8-bit codes) and EXR (of floats) can be",
                                path));
    if (width <= 0 || height <= 0)
        throw Error(fmt::format("cannot write '{}': the image is empty or malformed ({}x{})", path, width, height));
    orCannotWrite(path, [&] { state_ = std::make_unique<State>(path, width, height, kind, encoding); });
}

ImageStream::~ImageStream() = default;

template <class Band>
void ImageStream::writeBand(const Band& band, int width, int height, PictureKind kind) {
    State& s = *state_;
    if (kind != s.kind || width != s.width || height <= 0 || s.rows + height > s.height)
        throw Error(fmt::format("cannot write '{}': a band of {}x{} rows does not fit the {}x{} picture at row {}", s.path,
                                width, height, s.width, s.height, s.rows));
    orCannotWrite(s.path, [&] {
        if constexpr (std::is_same_v<Band, Image8>)
            s.png->write(Rows8(band));
        else
            s.exr->write(band);
    });
    s.rows += height;
}

void ImageStream::write(const Image8& rows) { writeBand(rows, rows.width, rows.height, PictureKind::Codes); }
void ImageStream::write(const Image& rows) { writeBand(rows, rows.width, rows.height, PictureKind::Floats); }
void ImageStream::write(const AovLayers& rows) {
    writeBand(rows, rows.colour.width, rows.colour.height, PictureKind::Layers);
}

void ImageStream::finish() {
    State& s = *state_;
    if (s.rows != s.height)
        throw Error(fmt::format("cannot write '{}': {} of its {} rows were given", s.path, s.rows, s.height));
    orCannotWrite(s.path, [&] {
        if (s.exr) s.exr->finish();
        s.temp.commit(s.path);
    });
}

}  // namespace raycast
