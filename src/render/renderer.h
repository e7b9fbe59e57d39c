// Rendering a whole image: tiles on oneTBB's scheduler, every pixel independent of the others
// and of the thread that renders it, so any thread count gives the same bytes.
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "accel/scene_accel.h"
#include "core/error.h"
#include "image/image.h"

namespace raycast {

// What to write into the pixels: shaded colour, or a debugging / testing channel (an AOV,
// "arbitrary output variable"). AOVs use one ray through each pixel centre.
enum class Aov {
    Colour,
    Normal,  // (N + 1) / 2 of the surface's own normal; background 0
    Depth,   // distance from the eye to the primary hit; background 0 (use a PFM output)
    Id,      // a distinct colour per object (objectIdColour); background 0
    ObjectIndex,  // 1 + the object's index in every channel (exact in float: maxObjects < 2^24); background 0
};

// The cores this process may run on (its CPU affinity, as oneTBB counts them): the most worker
// threads a render uses.
int availableThreads();

struct RenderOptions {
    int  threads  = 0;     // worker threads; 0 uses every core, more than availableThreads() are as many
    Aov  aov      = Aov::Colour;
    bool progress = false; // draw a progress bar on stderr for renders over a second
    const std::atomic<bool>* cancel = nullptr;  // when it turns true (e.g. from a signal handler),
                                                // no further tile starts and the render throws Interrupted
};

// Thrown by render() and renderPass() when RenderOptions::cancel turned true; the film is then incomplete.
class Interrupted : public Error {
public:
    Interrupted() : Error("the render was interrupted") {}
};

struct RenderStats {
    double        seconds = 0;  // wall-clock render time
    std::uint64_t rays    = 0;  // primary, shadow and reflection rays cast
};

// Renders at scene.image's width, height and samples.
Image render(const SceneAccel& accel, const RenderOptions& options = {}, RenderStats* stats = nullptr);

// The same picture straight in 8-bit codes: the bytes encode8Bit(render(...), encoding) gives,
// for a quarter of the memory. For 8-bit outputs, whose whole-process time is dominated on
// this VM by first touches of fresh memory (about 2 ms of CPU per MiB).
Image8 renderEncoded(const SceneAccel& accel, Encoding encoding, const RenderOptions& options = {},
                     RenderStats* stats = nullptr);

// What one pass looks through. render() uses the scene's own camera and image; the viewer moves
// the camera and renders small previews while it moves.
struct View {
    CameraSettings camera;
    int width           = 0;  // pixels
    int height          = 0;
    int samplesPerPixel = 1;  // size of the stratified pattern (render/sampler.h) passes draw from
};
View sceneView(const Scene& scene);
// What render() and renderEncoded() look through: the scene's view, one sample for an AOV.
View renderedView(const Scene& scene, Aov aov);

// Per-pixel sums of samples, for the viewer's progressive refinement: passes over consecutive
// sample ranges accumulate into one film. Sums are floats in a huge-page buffer (a double film
// of a 1080p picture cost 50 MB of first-touch page faults, more than the render itself).
struct Film {
    int width   = 0;
    int height  = 0;
    int samples = 0;       // samples summed into every pixel so far
    Image::Buffer sum;     // width * height * 3 floats, row-major from the top-left pixel; unset
                           // until the first pass (firstSample 0) writes it

    Film() = default;
    Film(int w, int h) : width(w), height(h), sum(static_cast<std::size_t>(w) * h * 3) {}
    Image resolve() const;  // sum / samples (black while samples is 0)
    Image release() &&;     // the same, dividing in place instead of copying
};

// Adds samples [firstSample, endSample) of the view's pattern to every pixel of `film`, which
// must have the view's size; film.samples grows by endSample - firstSample. A pass from sample 0
// starts the film afresh. Passes must come in order of their sample ranges for the sums to
// match one render over the whole range.
void renderPass(const SceneAccel& accel, const View& view, int firstSample, int endSample, Film& film,
                const RenderOptions& options = {}, RenderStats* stats = nullptr);

// The colour --aov id gives object `id`: a hash spread over hues, never black.
Colour objectIdColour(std::uint32_t id);

}  // namespace raycast
