// OpenEXR through the OpenEXR library (Debian's libopenexr-dev; Kainz, Bogart and Hess, "The
// OpenEXR Image File Format"), ZIP-compressed scan lines. Channel names are the format's
// standard ones, which Nuke and Blender map to their passes: R, G, B (half: linear colour), Z
// (float: distance from the viewer), id (uint: object identifier), and the layer N for normals
// as N.X, N.Y, N.Z (half), the layer.channel naming of multi-layer files.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfOutputFile.h>

#include <cerrno>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <Imath/half.h>

#include "core/error.h"
#include "image/encoders.h"

namespace raycast {
namespace {

// OpenEXR writes through an OStream, which seeks back to fill in the line offset table: this
// one is the temporary file writeImage opened.
class StdioStream : public Imf::OStream {
public:
    explicit StdioStream(std::FILE* file) : Imf::OStream("exr"), file_(file) {}
    void write(const char c[], int n) override { writeBytes(file_, c, static_cast<std::size_t>(n)); }
    std::uint64_t tellp() override { return static_cast<std::uint64_t>(ftello(file_)); }
    void seekp(std::uint64_t pos) override {
        if (fseeko(file_, static_cast<off_t>(pos), SEEK_SET) != 0) throw Error("cannot seek in the output file");
    }

private:
    std::FILE* file_;
};

// Half copies of one channel of an RGB image (OpenEXR converts float slices to half too, but
// the rounding is then its own; Imath's half(float) is the one the tests compare with).
std::vector<Imath::half> halfChannel(const Image& image, int channel) {
    std::vector<Imath::half> out(static_cast<std::size_t>(image.width) * image.height);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = Imath::half(image.rgb[3 * i + channel]);
    return out;
}

class ExrWriter {
public:
    ExrWriter(int width, int height) : header_(width, height), width_(width) {}

    void addHalf(const char* name, std::vector<Imath::half> values) {
        halves_.push_back(std::move(values));
        add(name, Imf::HALF, reinterpret_cast<char*>(halves_.back().data()), sizeof(Imath::half));
    }
    void addFloat(const char* name, const float* values) { add(name, Imf::FLOAT, const_cast<float*>(values), sizeof(float)); }
    void addUint(const char* name, const std::uint32_t* values) {
        add(name, Imf::UINT, const_cast<std::uint32_t*>(values), sizeof(std::uint32_t));
    }
    void addRgb(const Image& image, const char* r, const char* g, const char* b) {
        addHalf(r, halfChannel(image, 0));
        addHalf(g, halfChannel(image, 1));
        addHalf(b, halfChannel(image, 2));
    }

    void write(std::FILE* out) {
        try {
            StdioStream stream(out);
            Imf::OutputFile file(stream, header_, 1);
            file.setFrameBuffer(frame_);
            file.writePixels(header_.dataWindow().max.y - header_.dataWindow().min.y + 1);
        } catch (const Error&) {
            throw;
        } catch (const std::exception& e) {
            throw Error(e.what());
        }
    }

private:
    void add(const char* name, Imf::PixelType type, void* base, std::size_t size) {
        header_.channels().insert(name, Imf::Channel(type));
        frame_.insert(name, Imf::Slice(type, static_cast<char*>(base), size, size * static_cast<std::size_t>(width_)));
    }

    Imf::Header header_;
    Imf::FrameBuffer frame_;
    int width_;
    std::vector<std::vector<Imath::half>> halves_;
};

}  // namespace

void writeExr(std::FILE* out, const Image& image) {
    ExrWriter writer(image.width, image.height);
    writer.addRgb(image, "R", "G", "B");
    writer.write(out);
}

void writeExr(std::FILE* out, const AovLayers& layers) {
    const Image& c = layers.colour;
    ExrWriter writer(c.width, c.height);
    writer.addRgb(c, "R", "G", "B");
    writer.addRgb(layers.normal, "N.X", "N.Y", "N.Z");
    writer.addFloat("Z", layers.depth.data());
    writer.addUint("id", layers.id.data());
    writer.write(out);
}

}  // namespace raycast
