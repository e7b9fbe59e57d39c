// The error callbacks that write_png.cpp and read_image.cpp give libpng. libpng reports a
// failure by longjmp back to the caller's setjmp(png_jmpbuf(png)); the jump must cross no C++
// object with a destructor, so the reason is kept in this plain struct (libpng's error pointer)
// and the functions that call setjmp hold only trivially destructible locals.
#pragma once

#include <png.h>

#include <csetjmp>
#include <cstdio>

namespace raycast {

struct PngErrorText {
    char message[256] = {};
};

[[noreturn]] inline void onPngError(png_structp png, png_const_charp message) {
    auto* text = static_cast<PngErrorText*>(png_get_error_ptr(png));
    std::snprintf(text->message, sizeof text->message, "%s", message);
    std::longjmp(png_jmpbuf(png), 1);
}

// Warnings concern ancillary data we neither write nor read; libpng would print them to stderr.
inline void onPngWarning(png_structp, png_const_charp) {}

}  // namespace raycast
