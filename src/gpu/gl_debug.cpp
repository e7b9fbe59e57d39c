#include "gpu/gl_debug.h"

#include <epoxy/gl.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include <fmt/format.h>

#include "gpu/gl_context.h"

namespace raycast::gpu {
namespace {

// A GL error in a debug build is a bug in the caller: report it where it happened and stop
// (throwing would unwind through the driver's C frames). Errors of the API only: a shader that
// does not compile is reported by Program, and running out of memory is no bug (the error flag
// stays set for checkGl to report).
void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint, GLenum, GLsizei, const GLchar* message, const void*) {
    if (source != GL_DEBUG_SOURCE_API || type != GL_DEBUG_TYPE_ERROR) return;
    if (std::strstr(message, "OUT_OF_MEMORY") || std::strstr(message, "out of memory")) return;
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

bool glDebugChecks() {
#ifdef NDEBUG
    static const bool on = [] {
        const char* v = std::getenv("RAYCAST_GL_DEBUG");
        return v && *v && std::string_view(v) != "0";
    }();
    return on;
#else
    return true;
#endif
}

void enableDebugChecks() {
    if (!glDebugChecks()) return;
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
