#include "gpu/gl_debug.h"

#include <epoxy/gl.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

#include "gpu/gl_context.h"

namespace raycast::gpu {
namespace {

// A GL error in a debug build is a bug in the caller: report it where it happened and stop
// (throwing would unwind through the driver's C frames). Running out of memory is no bug: the
// error flag stays set for checkGl to report.
void GLAPIENTRY onDebugMessage(GLenum, GLenum type, GLuint, GLenum, GLsizei, const GLchar* message, const void*) {
    if (type != GL_DEBUG_TYPE_ERROR || std::strstr(message, "OUT_OF_MEMORY") || std::strstr(message, "out of memory")) return;
    std::fprintf(stderr, "raycast: GL error: %s\n", message);
    std::abort();
}

const char* errorName(GLenum e) {
    switch (e) {
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        default: return "GL error";
    }
}

}  // namespace

void enableDebugChecks() {
    if constexpr (!glDebugChecks) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onDebugMessage, nullptr);
}

void checkGl(const char* what) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) return;
    while (glGetError() != GL_NO_ERROR) {}
    if (e == GL_OUT_OF_MEMORY) throw GpuError(fmt::format("the GPU ran out of memory for {}", what));
    throw GpuError(fmt::format("{} failed on the GPU ({})", what, errorName(e)));
}

}  // namespace raycast::gpu
