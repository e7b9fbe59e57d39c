// The error handler that write_jpeg.cpp and read_image.cpp give libjpeg. libjpeg reports a
// failure through a callback that must not return; it jumps back to the caller's setjmp with
// longjmp, the library's documented way (libjpeg.txt, "Error handling"). The jump crosses only
// libjpeg's C frames: the functions that call setjmp keep the reason in this plain struct and
// create no C++ object with a destructor between setjmp and the calls into libjpeg.
#pragma once

#include <csetjmp>
#include <cstdio>

#include <jpeglib.h>

namespace raycast {

struct JpegError {
    jpeg_error_mgr manager;  // first, so libjpeg's pointer to it is a pointer to this
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

extern "C" inline void onJpegError(j_common_ptr info) {
    JpegError* error = reinterpret_cast<JpegError*>(info->err);
    (*info->err->format_message)(info, error->message);
    std::longjmp(error->jump, 1);
}

// Warnings (corrupt data libjpeg recovered from) would go to stderr: a reader keeps quiet.
extern "C" inline void onJpegWarning(j_common_ptr, int) {}

// Makes `error` the handler of `info`'s library calls.
inline jpeg_error_mgr* jpegErrorHandler(JpegError& error) {
    jpeg_error_mgr* manager = jpeg_std_error(&error.manager);
    manager->error_exit = onJpegError;
    manager->emit_message = onJpegWarning;
    return manager;
}

}  // namespace raycast
