// An OpenGL 4.5 core context for compute work, made by EGL without any window, on the best
// device the machine has; or the context of the viewer's window, adopted as it is.
//
// Devices come from EGL_EXT_device_enumeration and EGL_EXT_platform_device (one EGL display per
// GPU, also on NVIDIA's driver through libglvnd), hardware devices before software ones
// (EGL_MESA_device_software marks Mesa's llvmpipe); where that is missing, Mesa's surfaceless
// platform (EGL_MESA_platform_surfaceless) gives its default device. GL entry points are
// resolved by libepoxy. Every failure is a GpuError naming what was tried.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"

namespace raycast::gpu {

// What stops the GPU renderer: no usable GL 4.5 device, a shader that does not compile, a scene
// beyond the device's limits. One line, for the command to print before exiting with 1.
class GpuError : public Error {
public:
    using Error::Error;
};

struct DeviceInfo {
    std::string platform;  // how the context was made, e.g. "EGL device 0 of 1, software"
    std::string vendor;    // GL_VENDOR
    std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;   // GL_VERSION
    bool software = false; // a rasteriser running on the CPU (llvmpipe, softpipe, swrast)
};

struct DeviceLimits {
    std::int64_t maxStorageBlockBytes = 0;  // GL_MAX_SHADER_STORAGE_BLOCK_SIZE: one buffer's reach
    int maxComputeStorageBlocks = 0;        // GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS
    int maxComputeInvocations = 0;          // GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS
    int maxTextureSize = 0;                 // GL_MAX_TEXTURE_SIZE
    std::int64_t maxTextureBufferTexels = 0;  // GL_MAX_TEXTURE_BUFFER_SIZE
};

class GlContext {
public:
    // A headless context on the first device that gives GL 4.5 core: hardware first, then
    // software. RAYCAST_EGL_DEVICE=N in the environment picks device N of the enumeration.
    static std::unique_ptr<GlContext> createHeadless();
    // Every device createHeadless would try, in its order, each with what it gives: the GL
    // renderer and version, or why it failed (for scripts/gpu-check.sh's report).
    static std::vector<std::string> surveyDevices();
    // The context current on this thread (made by the viewer's window), which its maker keeps
    // and destroys; `platform` says where it came from. Throws GpuError below GL 4.5.
    static std::unique_ptr<GlContext> adoptCurrent(std::string platform);

    ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    void makeCurrent() const;  // headless contexts only; an adopted one is the window's to make current
    const DeviceInfo& info() const { return info_; }
    const DeviceLimits& limits() const { return limits_; }

private:
    GlContext() = default;
    void describe(std::string platform);  // reads the strings and limits of the current context

    void* display_ = nullptr;  // EGLDisplay, EGLContext, EGLSurface: null when adopted
    void* context_ = nullptr;
    void* surface_ = nullptr;
    DeviceInfo info_;
    DeviceLimits limits_;
};

}  // namespace raycast::gpu
