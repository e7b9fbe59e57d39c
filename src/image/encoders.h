// The per-format encoders behind writeImage (image/write_image.h). Each writes one complete file
// to an open stream and throws Error with the reason on failure; writeImage owns the temporary
// file, names the path in the message and removes what was written.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

#include "image/aov_layers.h"
#include "image/image.h"
#include "image/rows8.h"
#include "image/write_image.h"

namespace raycast {

void writePng(std::FILE* out, const Rows8& rows);

// A PNG written as its rows come, top to bottom, in pieces of any height (the bands of a poster):
// the same bytes as writePng of the whole picture, since the file's deflate bands depend on the
// picture's size alone and each is compressed once all its rows have come. The rows of a band
// that a piece leaves incomplete wait in a buffer of one band (about 1 MiB, at least 64 rows).
class PngStream {
public:
    PngStream(std::FILE* out, int width, int height, Encoding encoding);  // writes the header
    void write(const Rows8& rows);  // the next rows.height() rows; the last one ends the file

    struct Band;  // one band's deflated bytes

private:
    void emit(Band& band, int rows);

    std::FILE*                out_;
    int                       width_, height_, rowsPerBand_ = 0;
    int                       rowsDone_ = 0;     // rows written to the file
    int                       pendingRows_ = 0;  // rows waiting in pending_
    Image8                    pending_;
    std::vector<std::uint8_t> previous_;         // codes of the row above the next band (zeros at the top)
    unsigned long             adler_ = 1;        // Adler-32 of the filtered rows written
};
void writeTga(std::FILE* out, const Rows8& rows);
void writePpm(std::FILE* out, const Rows8& rows);
void writeJpeg(std::FILE* out, const Rows8& rows, int quality);  // quality 1 to 100
void writePfm(std::FILE* out, const Image& image);  // always linear floats
void writeExr(std::FILE* out, const Image& image);   // half-float R, G, B, linear
void writeExr(std::FILE* out, const AovLayers& layers);  // R G B, N.X N.Y N.Z, Z, id (write_exr.cpp)

// An OpenEXR file written as its rows come, top to bottom, in bands of any height: the same bytes
// as writeExr of the whole picture (OpenEXR compresses each 16-line chunk once all its lines have
// come). `layers`: the channels of writeExr(AovLayers), given by write(const AovLayers&); else
// R, G, B, given by write(const Image&). Throws Error on failure.
class ExrStream {
public:
    ExrStream(std::FILE* out, int width, int height, bool layers);  // writes the header
    ~ExrStream();
    ExrStream(const ExrStream&) = delete;
    ExrStream& operator=(const ExrStream&) = delete;

    void write(const Image& band);      // the next band.height rows
    void write(const AovLayers& band);  // the same, every layer band.colour.height rows
    void finish();                      // after the last row: writes the line offset table

private:
    void write(const Image& colour, const Image* normal, const float* depth, const std::uint32_t* id);

    struct State;
    std::unique_ptr<State> state_;
    int width_, height_, rowsDone_ = 0;
    bool layers_;
};

// fwrite that throws Error carrying strerror(errno) on a short write.
void writeBytes(std::FILE* out, const void* data, std::size_t size);

}  // namespace raycast
