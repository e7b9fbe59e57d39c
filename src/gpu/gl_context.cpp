#include "gpu/gl_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include <fmt/format.h>

#include "gpu/gl_debug.h"

namespace raycast::gpu {
namespace {

std::string eglErrorText() {
    const EGLint e = eglGetError();
    switch (e) {
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        default: return fmt::format("EGL error 0x{:x}", e);
    }
}

bool hasWord(const char* list, const char* word) {
    if (!list) return false;
    const std::size_t n = std::strlen(word);
    for (const char* p = list; (p = std::strstr(p, word)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

// CPU rasterisers, known by their GL_RENDERER (the surfaceless platform does not say).
bool softwareRenderer(const std::string& renderer) {
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "SWR"})
        if (renderer.find(name) != std::string::npos) return true;
    return false;
}

struct Made {
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;
};

// A GL 4.5 core context current on `display`, without a surface where the display allows it
// (EGL_KHR_surfaceless_context, EGL_KHR_no_config_context), else on a 1x1 pbuffer. Returns
// what went wrong, or "" on success.
std::string makeContext(EGLDisplay display, Made& made) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return "eglInitialize failed: " + eglErrorText();
    if (major == 1 && minor < 5 && !epoxy_has_egl_extension(display, "EGL_KHR_create_context"))
        return fmt::format("EGL {}.{} without EGL_KHR_create_context", major, minor);
    if (!eglBindAPI(EGL_OPENGL_API)) return "no desktop OpenGL on this display: " + eglErrorText();
    const bool configless = epoxy_has_egl_extension(display, "EGL_KHR_no_config_context") ||
                            epoxy_has_egl_extension(display, "EGL_MESA_configless_context");
    const bool surfaceless = epoxy_has_egl_extension(display, "EGL_KHR_surfaceless_context");
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!configless || !surfaceless) {
        const EGLint want[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint count = 0;
        if (!eglChooseConfig(display, want, &config, 1, &count) || count == 0)
            return "no EGL config for desktop OpenGL with a pbuffer";
    }
    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
        EGL_CONTEXT_OPENGL_DEBUG, glDebugChecks() ? EGL_TRUE : EGL_FALSE,
        EGL_NONE};
    made.context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
    if (made.context == EGL_NO_CONTEXT) return "no OpenGL 4.5 core context: " + eglErrorText();
    if (!surfaceless || config != EGL_NO_CONFIG_KHR) {
        const EGLint size[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
        made.surface = eglCreatePbufferSurface(display, config, size);
        if (made.surface == EGL_NO_SURFACE) {
            eglDestroyContext(display, made.context);
            return "no pbuffer surface: " + eglErrorText();
        }
    }
    if (!eglMakeCurrent(display, made.surface, made.surface, made.context)) {
        const std::string failure = "eglMakeCurrent failed: " + eglErrorText();
        if (made.surface != EGL_NO_SURFACE) eglDestroySurface(display, made.surface);
        eglDestroyContext(display, made.context);
        return failure;
    }
    return {};
}

// The GL version current now, as 10 * major + minor (45 for 4.5), 0 when none is current.
int currentGlVersion() { return epoxy_gl_version(); }

struct Candidate {
    EGLDisplay display;
    std::string name;
};

// The displays to try, in order: one per EGL device (hardware first, or the one
// RAYCAST_EGL_DEVICE names), then Mesa's surfaceless platform.
std::vector<Candidate> candidates() {
    std::vector<Candidate> out;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (hasWord(client, "EGL_EXT_device_enumeration") && hasWord(client, "EGL_EXT_platform_device")) {
        EGLint count = 0;
        eglQueryDevicesEXT(0, nullptr, &count);
        std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(std::max(count, 0)));
        if (count > 0) eglQueryDevicesEXT(count, devices.data(), &count);
        devices.resize(static_cast<std::size_t>(std::max(count, 0)));
        const char* chosen = std::getenv("RAYCAST_EGL_DEVICE");
        std::vector<Candidate> hardware, software;
        for (std::size_t i = 0; i < devices.size(); ++i) {
            if (chosen && std::atoi(chosen) != static_cast<int>(i)) continue;
            const char* ext = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
            const bool cpu = hasWord(ext, "EGL_MESA_device_software");
            std::string node;
            if (hasWord(ext, "EGL_EXT_device_drm"))
                if (const char* file = eglQueryDeviceStringEXT(devices[i], EGL_DRM_DEVICE_FILE_EXT)) node = file;
            Candidate c{eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
                        fmt::format("EGL device {} of {}, {}{}", i, devices.size(), cpu ? "software" : "hardware",
                                    node.empty() ? "" : ", " + node)};
            if (c.display == EGL_NO_DISPLAY) continue;
            (cpu ? software : hardware).push_back(c);
        }
        out.insert(out.end(), hardware.begin(), hardware.end());
        out.insert(out.end(), software.begin(), software.end());
    }
    if (hasWord(client, "EGL_MESA_platform_surfaceless")) {
        const EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY) out.push_back({d, "EGL surfaceless platform"});
    }
    return out;
}

}  // namespace

namespace {

// Makes a GL 4.5 context current on candidate `c`, or says why not.
std::string tryCandidate(const Candidate& c, Made& made) {
    std::string failure = makeContext(c.display, made);
    if (failure.empty() && currentGlVersion() < 45) {
        failure = fmt::format("OpenGL {}.{} only", currentGlVersion() / 10, currentGlVersion() % 10);
        eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (made.surface != EGL_NO_SURFACE) eglDestroySurface(c.display, made.surface);
        eglDestroyContext(c.display, made.context);
    }
    return failure;
}

// libepoxy resolves EGL itself; without libEGL.so.1 on the machine its first call aborts, so look first.
void requireEgl() {
    if (!epoxy_has_egl()) throw GpuError("no usable OpenGL 4.5 device: libEGL.so.1 is not installed");
}

}  // namespace

std::unique_ptr<GlContext> GlContext::createHeadless() {
    requireEgl();
    std::vector<std::string> tried;
    for (const Candidate& c : candidates()) {
        Made made;
        if (const std::string failure = tryCandidate(c, made); !failure.empty()) {
            tried.push_back(fmt::format("{}: {}", c.name, failure));
            continue;
        }
        std::unique_ptr<GlContext> context(new GlContext);
        context->display_ = c.display;
        context->context_ = made.context;
        context->surface_ = made.surface;
        context->describe(c.name);
        return context;
    }
    if (tried.empty()) tried.push_back("EGL offers neither EGL_EXT_platform_device nor EGL_MESA_platform_surfaceless");
    throw GpuError(fmt::format("no usable OpenGL 4.5 device ({})", fmt::join(tried, "; ")));
}

std::vector<std::string> GlContext::surveyDevices() {
    requireEgl();
    std::vector<std::string> out;
    for (const Candidate& c : candidates()) {
        Made made;
        const std::string failure = tryCandidate(c, made);
        if (!failure.empty()) {
            out.push_back(fmt::format("{}: {}", c.name, failure));
            continue;
        }
        out.push_back(fmt::format("{}: {}, OpenGL {}", c.name, reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
                                  reinterpret_cast<const char*>(glGetString(GL_VERSION))));
        eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (made.surface != EGL_NO_SURFACE) eglDestroySurface(c.display, made.surface);
        eglDestroyContext(c.display, made.context);
    }
    return out;
}

std::unique_ptr<GlContext> GlContext::adoptCurrent(std::string platform) {
    const int version = currentGlVersion();
    if (version < 45)
        throw GpuError(fmt::format("no usable OpenGL 4.5 device: {} gives OpenGL {}.{}", platform, version / 10, version % 10));
    std::unique_ptr<GlContext> context(new GlContext);
    context->describe(std::move(platform));
    return context;
}

GlContext::~GlContext() {
    if (!context_) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_) eglDestroySurface(display_, surface_);
    eglDestroyContext(display_, context_);
    // The display stays initialised: eglTerminate is not reference-counted, and another
    // context (a second renderer in the same process) may still live on it.
}

void GlContext::makeCurrent() const {
    if (context_ && !eglMakeCurrent(display_, surface_, surface_, context_))
        throw GpuError("cannot make the GPU context current: " + eglErrorText());
}

void GlContext::describe(std::string platform) {
    auto text = [](GLenum name) {
        const GLubyte* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    info_.platform = std::move(platform);
    info_.vendor = text(GL_VENDOR);
    info_.renderer = text(GL_RENDERER);
    info_.version = text(GL_VERSION);
    info_.software = softwareRenderer(info_.renderer) || info_.platform.find(", software") != std::string::npos;
    GLint64 blockBytes = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &blockBytes);
    limits_.maxStorageBlockBytes = blockBytes;
    glGetIntegerv(GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS, &limits_.maxComputeStorageBlocks);
    glGetIntegerv(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS, &limits_.maxComputeInvocations);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limits_.maxTextureSize);
    GLint64 texels = 0;
    glGetInteger64v(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
    limits_.maxTextureBufferTexels = texels;
    enableDebugChecks();
}

}  // namespace raycast::gpu
