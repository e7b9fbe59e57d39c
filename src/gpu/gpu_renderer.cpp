#include "gpu/gpu_renderer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <deque>
#include <stdexcept>

#include <fmt/format.h>

#include "gpu/gl_debug.h"
#include "gpu/gl_objects.h"
#include "gpu/glsl_expression.h"
#include "gpu/gpu_scene.h"
#include "gpu/trace_program.h"
#include "image/srgb.h"
#include "render/camera.h"

namespace raycast::gpu {
namespace {

// Tiles are squares of this many pixels a side (a multiple of the work group's 8), split further
// by samples so that one dispatch holds at most GpuOptions::samplesPerDispatch pixel-samples.
constexpr int tileSide = 512;
// Dispatches queued at once: enough to keep the GPU busy while the next is issued, few enough
// that a cancel request is honoured within two dispatches.
constexpr std::size_t inFlight = 2;

int aovCode(Aov aov) {
    switch (aov) {
        case Aov::Colour: return 0;
        case Aov::Normal: return 1;
        case Aov::Depth: return 2;
        case Aov::Id: return 3;
        case Aov::ObjectIndex: return 4;
    }
    return 0;
}

void setVec3(GLuint program, GLint location, const Vec3& v) {
    glProgramUniform3f(program, location, static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z));
}

}  // namespace

struct GpuRenderer::State {
    const GlContext& context;
    GpuOptions options;
    SceneBuffers buffers;
    GpuScene scene;
    Program trace;
    Program resolve;
    Texture film;        // rgba32f sums
    Texture codes;       // rgba8 codes of the mean
    int samples = 0;     // summed into the film so far
    GpuPassStats totals; // every pass since the renderer was made
    TimestampQuery passStart, passEnd;

    State(const SceneAccel& a, const GlContext& c, const GpuOptions& o)
        : context(c), options(o), buffers(layOutScene(a)),
          scene(buffers, c.limits(), o.maxPageBytes),
          trace({{GL_COMPUTE_SHADER, traceProgramPieces(buffers, scene.paging(), implicitFunctionsGlsl(a.scene(), buffers))}}),
          resolve({{GL_COMPUTE_SHADER, resolveProgramPieces()}}) {
        const Scene& s = a.scene();
        const GLuint p = trace.id();
        glProgramUniform1ui(p, trace.uniform("objectCount"), static_cast<GLuint>(buffers.objects.size()));
        glProgramUniform1ui(p, trace.uniform("lightCount"), static_cast<GLuint>(buffers.lights.size()));
        setVec3(p, trace.uniform("background"), s.image.background);
        glProgramUniform1i(p, trace.uniform("maxDepth"), s.image.maxDepth);
        glProgramUniform1ui(p, trace.uniform("sceneNodeCount"), static_cast<GLuint>(buffers.sceneNodes.size()));
        glProgramUniform1ui(p, trace.uniform("unboundedFirst"), buffers.unboundedFirst);
        glProgramUniform1ui(p, trace.uniform("unboundedCount"), buffers.unboundedCount);
        const std::array<float, 256> thresholds = srgbCodeThresholds();
        glProgramUniform1fv(resolve.id(), resolve.uniform("srgbThreshold"), 256, thresholds.data());
        warmUp();
        checkGl("setting up the GPU renderer");
    }

    // One dispatch of each kernel, of no samples, so that a driver that compiles at the first
    // dispatch (llvmpipe) does so now, as part of the set-up, not of the first picture.
    void warmUp() {
        ensureFilm(1, 1);
        glProgramUniform1i(trace.id(), trace.uniform("firstSample"), 0);
        glProgramUniform1i(trace.id(), trace.uniform("endSample"), 0);
        glProgramUniform2i(trace.id(), trace.uniform("viewSize"), 0, 0);
        glUseProgram(trace.id());
        scene.bind();
        glBindImageTexture(0, film.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
        glDispatchCompute(1, 1, 1);
        glUseProgram(resolve.id());
        glProgramUniform2i(resolve.id(), resolve.uniform("viewSize"), 0, 0);
        glBindImageTexture(0, film.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA32F);
        glBindImageTexture(1, codes.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
        glDispatchCompute(1, 1, 1);
        glFinish();
    }

    void ensureFilm(int width, int height) {
        if (film.width() == width && film.height() == height) return;
        const int limit = context.limits().maxTextureSize;
        if (width > limit || height > limit)
            throw GpuError(fmt::format("the picture exceeds this GPU's limits: {}x{} pixels, textures reach {}", width, height, limit));
        film = Texture(GL_RGBA32F, width, height, "the film");
        codes = Texture(GL_RGBA8, width, height, "the picture");
    }
};

GpuRenderer::GpuRenderer(const SceneAccel& accel, const GlContext& context, const GpuOptions& options)
    : state_(std::make_unique<State>(accel, context, options)) {}

GpuRenderer::~GpuRenderer() = default;

const DeviceInfo& GpuRenderer::device() const { return state_->context.info(); }

int GpuRenderer::filmSamples() const { return state_->samples; }

unsigned GpuRenderer::displayTexture() const { return state_->codes.id(); }

void GpuRenderer::accumulate(const View& view, int firstSample, int endSample, const RenderOptions& options,
                             GpuPassStats* stats) const {
    State& s = *state_;
    const auto start = std::chrono::steady_clock::now();
    if (firstSample == 0) {
        s.ensureFilm(view.width, view.height);
        s.samples = 0;
    } else if (s.film.width() != view.width || s.film.height() != view.height) {
        throw std::logic_error("GpuRenderer::accumulate: a pass after the first must keep the film's size");
    }
    const int spp = view.samplesPerPixel;
    const Camera camera(view.camera, view.width, view.height);
    const GLuint p = s.trace.id();
    setVec3(p, s.trace.uniform("cameraOrigin"), camera.origin());
    setVec3(p, s.trace.uniform("cameraLook"), camera.look());
    setVec3(p, s.trace.uniform("cameraHorizontal"), camera.horizontal());
    setVec3(p, s.trace.uniform("cameraVertical"), camera.vertical());
    glProgramUniform1i(p, s.trace.uniform("cameraHasLens"), camera.hasLens());
    setVec3(p, s.trace.uniform("cameraLensRight"), camera.lensRight());
    setVec3(p, s.trace.uniform("cameraLensUp"), camera.lensUp());
    glProgramUniform1f(p, s.trace.uniform("cameraFocalDistance"), static_cast<float>(camera.focalDistance()));
    glProgramUniform2f(p, s.trace.uniform("inverseViewSize"), static_cast<float>(1.0 / view.width),
                       static_cast<float>(1.0 / view.height));
    glProgramUniform2i(p, s.trace.uniform("viewSize"), view.width, view.height);
    glProgramUniform1i(p, s.trace.uniform("samplesPerPixel"), spp);
    glProgramUniform1i(p, s.trace.uniform("aov"), aovCode(options.aov));
    const GLint tileOrigin = s.trace.uniform("tileOrigin"), first = s.trace.uniform("firstSample"),
                end = s.trace.uniform("endSample");

    glUseProgram(p);
    s.scene.bind();
    s.scene.resetCounters();
    glBindImageTexture(0, s.film.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);

    const int tile = std::min(tileSide, std::max(view.width, view.height));
    const std::int64_t tilePixels = std::int64_t{tile} * tile;
    const int chunk = static_cast<int>(std::clamp<std::int64_t>(s.options.samplesPerDispatch / tilePixels, 1, 1 << 30));
    std::deque<Fence> fences;
    std::size_t dispatches = 0;
    const auto cancelled = [&] { return options.cancel && options.cancel->load(std::memory_order_relaxed); };
    bool stopped = false;
    s.passStart.record();
    for (int y0 = 0; y0 < view.height && !stopped; y0 += tile) {
        for (int x0 = 0; x0 < view.width && !stopped; x0 += tile) {
            const int w = std::min(tile, view.width - x0), h = std::min(tile, view.height - y0);
            glProgramUniform2i(p, tileOrigin, x0, y0);
            for (int s0 = firstSample; s0 < endSample; s0 += chunk) {
                if (cancelled()) {
                    stopped = true;
                    break;
                }
                const int s1 = std::min(endSample, s0 + chunk);
                glProgramUniform1i(p, first, s0);
                glProgramUniform1i(p, end, s1);
                glDispatchCompute(static_cast<GLuint>((w + groupWidth - 1) / groupWidth),
                                  static_cast<GLuint>((h + groupHeight - 1) / groupHeight), 1);
                // The next dispatch of this tile reads the sums this one wrote.
                glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
                ++dispatches;
                fences.emplace_back();
                if (fences.size() > inFlight) {
                    fences.front().wait();
                    fences.pop_front();
                }
            }
        }
    }
    s.passEnd.record();
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    const KernelCounters counters = s.scene.readCounters();  // waits for the last dispatch
    checkGl("rendering on the GPU");
    if (stopped) throw Interrupted();
    if (counters.status & statusBlobTerms)
        throw GpuError("the scene exceeds the GPU renderer's limits: more blob terms overlap at one point of a ray than it "
                       "holds (docs/gpu.md, \"Limits\")");
    s.samples = (firstSample == 0 ? 0 : s.samples) + endSample - firstSample;
    GpuPassStats pass;
    pass.gpuSeconds = static_cast<double>(s.passEnd.nanoseconds() - s.passStart.nanoseconds()) * 1e-9;
    pass.rays = counters.rays;
    pass.dispatches = static_cast<int>(dispatches);
    pass.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    s.totals.gpuSeconds += pass.gpuSeconds;
    s.totals.rays += pass.rays;
    s.totals.dispatches += pass.dispatches;
    s.totals.seconds += pass.seconds;
    if (stats) *stats = pass;
}

void GpuRenderer::renderPass(const View& view, int firstSample, int endSample, Film& film, const RenderOptions& options,
                             RenderStats* stats) const {
    GpuPassStats pass;
    accumulate(view, firstSample, endSample, options, &pass);
    readFilm(film);
    if (stats) *stats = RenderStats{pass.seconds, pass.rays, 0};
}

Image8 GpuRenderer::renderEncoded(const View& view, Encoding encoding, const RenderOptions& options,
                                  RenderStats* stats) const {
    GpuPassStats pass;
    accumulate(view, 0, view.samplesPerPixel, options, &pass);
    Image8 codes = readCodes(encoding);
    if (stats) *stats = RenderStats{pass.seconds, pass.rays, 0};
    return codes;
}

GpuPassStats GpuRenderer::totals() const { return state_->totals; }

void GpuRenderer::readFilm(Film& film) const {
    const State& s = *state_;
    film = Film(s.film.width(), s.film.height());
    film.samples = s.samples;
    std::vector<float> rgba(static_cast<std::size_t>(s.film.width()) * s.film.height() * 4);
    glGetTextureImage(s.film.id(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(rgba.size() * sizeof(float)), rgba.data());
    checkGl("reading the film back");
    for (std::size_t i = 0, n = rgba.size() / 4; i < n; ++i)
        for (int c = 0; c < 3; ++c) film.sum[3 * i + c] = rgba[4 * i + c];
}

void GpuRenderer::resolve(Encoding encoding) const {
    State& s = *state_;
    const GLuint p = s.resolve.id();
    glProgramUniform2i(p, s.resolve.uniform("viewSize"), s.film.width(), s.film.height());
    // The CPU's Film::resolve multiplies by 1.0f / samples, rounded once, in float.
    const float scale = s.samples > 0 ? 1.0f / static_cast<float>(s.samples) : 0.0f;
    glProgramUniform1f(p, s.resolve.uniform("scale"), scale);
    glProgramUniform1i(p, s.resolve.uniform("srgb"), encoding == Encoding::Srgb);
    glUseProgram(p);
    glBindImageTexture(0, s.film.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA32F);
    glBindImageTexture(1, s.codes.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
    glDispatchCompute(static_cast<GLuint>((s.film.width() + 7) / 8), static_cast<GLuint>((s.film.height() + 7) / 8), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
    checkGl("resolving the picture");
}

Image8 GpuRenderer::readCodes(Encoding encoding) const {
    resolve(encoding);
    const State& s = *state_;
    Image8 image(s.codes.width(), s.codes.height(), encoding);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(s.codes.id(), 0, GL_RGB, GL_UNSIGNED_BYTE, static_cast<GLsizei>(image.rgb.size()), image.rgb.data());
    checkGl("reading the picture back");
    return image;
}

Image8 renderEncodedOnGpu(GpuRenderer& gpu, const Scene& scene, Encoding encoding, const RenderOptions& options,
                          GpuPassStats* stats) {
    const View view = renderedView(scene, options.aov);
    gpu.accumulate(view, 0, view.samplesPerPixel, options, stats);
    return gpu.readCodes(encoding);
}

Image renderOnGpu(GpuRenderer& gpu, const Scene& scene, const RenderOptions& options, GpuPassStats* stats) {
    const View view = renderedView(scene, options.aov);
    gpu.accumulate(view, 0, view.samplesPerPixel, options, stats);
    Film film;
    gpu.readFilm(film);
    return std::move(film).release();
}

}  // namespace raycast::gpu
