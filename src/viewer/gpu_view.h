// The viewer on the GPU (`raycast view --device gpu|auto`): passes rendered by the GPU renderer
// (gpu/gpu_renderer.h) into its film on the device, resolved there to the codes' texture that the
// window's OpenGL context draws without a copy back. Its implementation is gpu_view.cpp where the
// GPU renderer is built and gpu_view_none.cpp where it is not.
#pragma once

#include <memory>
#include <string>

#include "accel/scene_accel.h"
#include "render/renderer.h"
#include "viewer/window.h"

namespace raycast {

class GpuView : public GlPresenter {
public:
    // In the OpenGL context current now (the window's). Throws Error: below GL 4.5, or a build
    // without the GPU renderer.
    static std::unique_ptr<GpuView> create();
    // Whether the machine has a hardware GPU to render on (a headless probe): `auto` uses the GPU
    // only then. False in a build without the GPU renderer.
    static bool hardwareAvailable();

    // A new scene (its buffers and kernels); throws GpuError when it exceeds the device, and no
    // pass renders until a scene is set again.
    virtual void setScene(const SceneAccel& accel) = 0;
    // Adds samples [firstSample, endSample) of the view's pattern to the device film (sample 0
    // starts it afresh at the view's size) and resolves it for drawing.
    virtual RenderStats renderPass(const View& view, int firstSample, int endSample, const RenderOptions& options) = 0;
    // The film's mean, read back (screenshots).
    virtual Image picture() const = 0;
    virtual std::string device() const = 0;  // GL_RENDERER and where the context came from
};

}  // namespace raycast
