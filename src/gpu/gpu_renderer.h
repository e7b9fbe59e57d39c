// The GPU renderer: the same pictures as src/render/renderer.h, from OpenGL 4.5 compute shaders
// (docs/gpu.md). A second consumer of the validated Scene: its buffers are laid out from the same
// arrays and acceleration structures the CPU traces (gpu/scene_buffers.h), and its Implicit
// surfaces' GLSL comes from the same expression trees (gpu/glsl_expression.h).
//
// A pass adds samples of a view's stratified pattern to a film that stays on the GPU; it is
// dispatched in tiles small enough that no dispatch trips a desktop driver's watchdog, and with
// at most two dispatches queued, so that a cancel request stops it within two dispatches. The
// film is read back as float sums (the CPU's Film) or resolved on the GPU to the 8-bit codes of
// encode8Bit (a texture the viewer draws without a copy back, or an Image8).
#pragma once

#include <cstdint>
#include <memory>

#include "accel/scene_accel.h"
#include "gpu/gl_context.h"
#include "image/image.h"
#include "image/write_image.h"
#include "render/backend.h"
#include "render/renderer.h"

namespace raycast::gpu {

struct GpuOptions {
    // The most bytes one buffer of the mesh heap holds; 0: the device's limit. Tests set it small
    // to split a mesh over several buffers.
    std::int64_t maxPageBytes = 0;
    // Pixel-samples per dispatch: a dispatch covers a tile of pixels and a range of samples
    // holding at most this many (docs/gpu.md, "Dispatches").
    std::int64_t samplesPerDispatch = std::int64_t{1} << 20;
};

struct GpuPassStats {
    // The GPU's clock from before the first dispatch to after the last (GL_TIMESTAMP queries;
    // llvmpipe answers GL_TIME_ELAPSED with 0 for compute work).
    double        gpuSeconds = 0;
    double        seconds    = 0;  // wall-clock time of the pass, up to its last result read
    std::uint64_t rays       = 0;  // primary, shadow and reflection rays cast
    int           dispatches = 0;
};

// The render backend seam's second implementation (render/backend.h), beside the CPU renderer.
class GpuRenderer final : public RenderBackend {
public:
    // Lays out and uploads `accel`'s scene and compiles its programs on `context`, which must be
    // current on this thread whenever the renderer is used and outlive it; `accel` is read during
    // the construction only.
    // Throws GpuError: a scene beyond the device's limits, a shader that fails to compile.
    GpuRenderer(const SceneAccel& accel, const GlContext& context, const GpuOptions& options = {});
    ~GpuRenderer();
    GpuRenderer(const GpuRenderer&) = delete;
    GpuRenderer& operator=(const GpuRenderer&) = delete;

    // Adds samples [firstSample, endSample) of the view's pattern to the device film (a pass from
    // sample 0 starts it afresh at the view's size), as renderPass does on the CPU: colour, or
    // options.aov. Throws Interrupted when options.cancel turns true.
    void accumulate(const View& view, int firstSample, int endSample, const RenderOptions& options,
                    GpuPassStats* stats = nullptr) const;

    // The seam: a pass accumulates on the device and reads the sums back into `film`; the whole
    // picture in codes is resolved on the GPU and only the codes are read back.
    void renderPass(const View& view, int firstSample, int endSample, Film& film, const RenderOptions& options,
                    RenderStats* stats) const override;
    Image8 renderEncoded(const View& view, Encoding encoding, const RenderOptions& options,
                         RenderStats* stats) const override;
    // Every pass's figures added up since the renderer was made (--stats).
    GpuPassStats totals() const;

    // The film's sums, as renderPass leaves them in a CPU Film.
    void readFilm(Film& film) const;
    // The film's mean per pixel, 8-bit codes through `encoding` (the same codes encode8Bit gives
    // for the floats the CPU's Film would hold), resolved on the GPU into displayTexture().
    void resolve(Encoding encoding) const;
    Image8 readCodes(Encoding encoding) const;  // resolve, then read back
    // The GL name of the resolved codes' texture (GL_RGBA8, the film's size), for the viewer.
    unsigned displayTexture() const;

    int filmSamples() const;  // samples summed into every pixel of the device film
    const DeviceInfo& device() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

// The whole picture on the GPU: renderEncoded's codes and render's floats.
Image8 renderEncodedOnGpu(GpuRenderer& gpu, const Scene& scene, Encoding encoding, const RenderOptions& options,
                          GpuPassStats* stats = nullptr);
Image renderOnGpu(GpuRenderer& gpu, const Scene& scene, const RenderOptions& options, GpuPassStats* stats = nullptr);

}  // namespace raycast::gpu
