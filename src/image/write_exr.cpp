// OpenEXR through the OpenEXR library (Debian's libopenexr-dev; Kainz, Bogart and Hess, "The
// OpenEXR Image File Format"), ZIP-compressed scan lines in increasing y. Channel names are the
// format's standard ones, which Nuke and Blender map to their passes: R, G, B (half: linear
// colour), Z (float: distance from the viewer), id (uint: object identifier), and the layer N for
// normals as N.X, N.Y, N.Z (half), the layer.channel naming of multi-layer files.
//
// The scan lines go to the file band by band as they are given (a poster's bands, or the whole
// picture as one band): OpenEXR's OutputFile copies each writePixels call's lines into its own
// line buffers and compresses every 16-line chunk once its lines have all come, so the file does
// not depend on how the rows were cut, and memory holds one band.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfOutputFile.h>

#include <cerrno>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <Imath/half.h>

#include "core/error.h"
#include "image/encoders.h"

namespace raycast {
namespace {

// OpenEXR writes through an OStream, which seeks back to fill in the line offset table: this
// one is the temporary file the writer opened. OutputFile's destructor writes that table and
// swallows any exception, so the first failure is also kept here for finish() to report.
class StdioStream : public Imf::OStream {
public:
    explicit StdioStream(std::FILE* file) : Imf::OStream("exr"), file_(file) {}
    void write(const char c[], int n) override {
        try {
            writeBytes(file_, c, static_cast<std::size_t>(n));
        } catch (const Error& e) {
            if (!failure_) failure_ = e.message();
            throw;
        }
    }
    std::uint64_t tellp() override { return static_cast<std::uint64_t>(ftello(file_)); }
    void seekp(std::uint64_t pos) override {
        if (fseeko(file_, static_cast<off_t>(pos), SEEK_SET) != 0) {
            if (!failure_) failure_ = "cannot seek in the output file";
            throw Error(*failure_);
        }
    }
    const std::optional<std::string>& failure() const { return failure_; }

private:
    std::FILE* file_;
    std::optional<std::string> failure_;
};

// OpenEXR's exceptions as the project's Error.
template <class Step>
void orError(Step&& step) {
    try {
        step();
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(e.what());
    }
}

}  // namespace

struct ExrStream::State {
    State(std::FILE* out, const Imf::Header& header) : stream(out), file(std::in_place, stream, header, 1) {}
    StdioStream stream;
    std::optional<Imf::OutputFile> file;  // reset by finish(), which writes the line offset table
    std::vector<Imath::half> halves;      // a band's half channels, one after another
};

ExrStream::ExrStream(std::FILE* out, int width, int height, bool layers) : width_(width), height_(height), layers_(layers) {
    Imf::Header header(width, height);
    for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(Imf::HALF));
    if (layers) {
        for (const char* name : {"N.X", "N.Y", "N.Z"}) header.channels().insert(name, Imf::Channel(Imf::HALF));
        header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
        header.channels().insert("id", Imf::Channel(Imf::UINT));
    }
    orError([&] { state_ = std::make_unique<State>(out, header); });
}

ExrStream::~ExrStream() = default;

namespace {

// A slice of the frame buffer for rows [y0, y0 + rows) whose first pixel is at `data`.
Imf::Slice bandSlice(Imf::PixelType type, const void* data, std::size_t bytes, int width, int y0, int rows) {
    return Imf::Slice::Make(type, data, Imath::V2i(0, y0), width, rows, bytes, bytes * static_cast<std::size_t>(width));
}

}  // namespace

// Half copies of the band's RGB channels (OpenEXR converts float slices to half too, but the
// rounding is then its own; Imath's half(float) is the one the tests compare with), and the
// float and uint channels straight from the band.
void ExrStream::write(const Image& colour, const Image* normal, const float* depth, const std::uint32_t* id) {
    const int rows = colour.height, y0 = rowsDone_;
    if (colour.width != width_ || rows <= 0 || y0 + rows > height_ || (normal != nullptr) != layers_)
        throw Error("a band does not fit the EXR picture");
    const std::size_t pixels = static_cast<std::size_t>(width_) * rows;
    std::vector<Imath::half>& halves = state_->halves;
    halves.resize(pixels * (layers_ ? 6 : 3));
    Imf::FrameBuffer frame;
    const auto addRgb = [&](const Image& image, int first, const char* const names[3]) {
        for (int c = 0; c < 3; ++c) {
            Imath::half* out = halves.data() + pixels * static_cast<std::size_t>(first + c);
            for (std::size_t i = 0; i < pixels; ++i) out[i] = Imath::half(image.rgb[3 * i + c]);
            frame.insert(names[c], bandSlice(Imf::HALF, out, sizeof(Imath::half), width_, y0, rows));
        }
    };
    static constexpr const char* rgb[3] = {"R", "G", "B"};
    static constexpr const char* n[3] = {"N.X", "N.Y", "N.Z"};
    addRgb(colour, 0, rgb);
    if (layers_) {
        addRgb(*normal, 3, n);
        frame.insert("Z", bandSlice(Imf::FLOAT, depth, sizeof(float), width_, y0, rows));
        frame.insert("id", bandSlice(Imf::UINT, id, sizeof(std::uint32_t), width_, y0, rows));
    }
    orError([&] {
        state_->file->setFrameBuffer(frame);
        state_->file->writePixels(rows);
    });
    rowsDone_ += rows;
}

void ExrStream::write(const Image& band) { write(band, nullptr, nullptr, nullptr); }

void ExrStream::write(const AovLayers& band) {
    const std::size_t pixels = static_cast<std::size_t>(band.colour.width) * band.colour.height;
    if (band.normal.width != band.colour.width || band.normal.height != band.colour.height ||
        band.depth.size() != pixels || band.id.size() != pixels)
        throw Error("the AOV layers differ in size");
    write(band.colour, &band.normal, band.depth.data(), band.id.data());
}

void ExrStream::finish() {
    if (rowsDone_ != height_) throw Error("the EXR picture is incomplete");
    state_->file.reset();
    if (state_->stream.failure()) throw Error(*state_->stream.failure());
}

void writeExr(std::FILE* out, const Image& image) {
    ExrStream stream(out, image.width, image.height, false);
    stream.write(image);
    stream.finish();
}

void writeExr(std::FILE* out, const AovLayers& layers) {
    ExrStream stream(out, layers.colour.width, layers.colour.height, true);
    stream.write(layers);
    stream.finish();
}

}  // namespace raycast
