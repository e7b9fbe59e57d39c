// The per-format encoders behind writeImage (image/write_image.h). Each writes one complete file
// to an open stream and throws Error with the reason on failure; writeImage owns the temporary
// file, names the path in the message and removes what was written.
#pragma once

#include <cstddef>
#include <cstdio>

#include "image/aov_layers.h"
#include "image/image.h"
#include "image/rows8.h"
#include "image/write_image.h"

namespace raycast {

void writePng(std::FILE* out, const Rows8& rows);
void writeTga(std::FILE* out, const Rows8& rows);
void writePpm(std::FILE* out, const Rows8& rows);
void writeJpeg(std::FILE* out, const Rows8& rows, int quality);  // quality 1 to 100
void writePfm(std::FILE* out, const Image& image);  // always linear floats
void writeExr(std::FILE* out, const Image& image);   // half-float R, G, B, linear
void writeExr(std::FILE* out, const AovLayers& layers);  // R G B, N.X N.Y N.Z, Z, id (write_exr.cpp)

// fwrite that throws Error carrying strerror(errno) on a short write.
void writeBytes(std::FILE* out, const void* data, std::size_t size);

}  // namespace raycast
