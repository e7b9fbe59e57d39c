#include "render/renderer.h"

#include <chrono>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include "image/srgb.h"
#include "render/camera.h"
#include "render/progress.h"
#include "render/sampler.h"
#include "render/shading.h"

namespace raycast {
namespace {

constexpr int tileSize = 16;  // 16 x 16 pixels: enough work per task, small enough to balance

Colour aovValue(const SceneAccel& accel, const Ray& ray, Aov aov, std::uint64_t& rays, const TileEntry& entry) {
    ++rays;
    Hit hit;
    if (!accel.intersect(ray, 0.0, INFINITY, hit, entry)) return {};
    switch (aov) {
        case Aov::Normal: return 0.5 * (surfacePoint(accel.scene(), ray, hit).geometricNormal + Vec3{1, 1, 1});
        case Aov::Depth: return Vec3{1, 1, 1} * hit.surface.t;
        case Aov::Id: return objectIdColour(hit.object);
        case Aov::ObjectIndex: return Vec3{1, 1, 1} * (hit.object + 1.0);
        case Aov::Colour: break;
    }
    return {};
}

}  // namespace

int availableThreads() { return tbb::info::default_concurrency(); }

Colour objectIdColour(std::uint32_t id) {
    // Golden-ratio hue steps keep neighbouring ids far apart in colour.
    const double hue = std::fmod(0.1 + id * 0.6180339887498949, 1.0) * 6.0;
    const double f = hue - std::floor(hue);
    switch (static_cast<int>(hue)) {
        case 0: return {1, f, 0.2};
        case 1: return {1 - f, 1, 0.2};
        case 2: return {0.2, 1, f};
        case 3: return {0.2, 1 - f, 1};
        case 4: return {f, 0.2, 1};
        default: return {1, 0.2, 1 - f};
    }
}

View sceneView(const Scene& scene) {
    return {scene.camera, scene.image.width, scene.image.height, scene.image.samples};
}

View renderedView(const Scene& scene, Aov aov) {
    View view = sceneView(scene);
    if (aov != Aov::Colour) view.samplesPerPixel = 1;
    return view;
}

namespace {

Image averaged(int width, int height, int samples, Image::Buffer sum) {
    Image image;
    image.width = width;
    image.height = height;
    image.rgb = std::move(sum);
    if (samples > 1) {
        const float scale = 1.0f / static_cast<float>(samples);
        for (float& v : image.rgb) v *= scale;
    } else if (samples == 0) {
        std::fill(image.rgb.begin(), image.rgb.end(), 0.0f);
    }
    return image;
}

}  // namespace

Image Film::resolve() const { return averaged(width, height, samples, sum); }

Image Film::release() && { return averaged(width, height, samples, std::move(sum)); }

Image render(const SceneAccel& accel, const RenderOptions& options, RenderStats* stats) {
    const View view = renderedView(accel.scene(), options.aov);
    Film film(view.width, view.height);
    renderPass(accel, view, 0, view.samplesPerPixel, film, options, stats);
    return std::move(film).release();
}

namespace {

// The tile loop both films share: calls store(pixel, sums, n) with the sums of samples
// [firstSample, endSample) of pixels pixel ... pixel + n - 1 of one row (a tile's width), each
// pixel from one thread.
template <class Store>
void renderTiles(const SceneAccel& accel, const View& view, int firstSample, int endSample,
                 const RenderOptions& options, RenderStats* stats, Store&& store) {
    const int width = view.width, height = view.height, spp = view.samplesPerPixel;
    const Camera camera(view.camera, width, height);
    const Shader shader(accel);

    const int tilesX = (width + tileSize - 1) / tileSize, tilesY = (height + tileSize - 1) / tileSize;
    std::atomic<std::uint64_t> rayCount{0};
    const auto start = std::chrono::steady_clock::now();
    {
        Progress progress(static_cast<std::uint64_t>(tilesX) * tilesY, options.progress);
        // More threads than cores would only make oneTBB print a warning of its own.
        const int threads = options.threads > 0 ? std::min(options.threads, availableThreads()) : tbb::task_arena::automatic;
        tbb::task_arena arena(threads);
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY), [&](const tbb::blocked_range<int>& range) {
                std::uint64_t rays = 0;
                for (int tile = range.begin(); tile != range.end(); ++tile) {
                    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) break;
                    const int x0 = (tile % tilesX) * tileSize, y0 = (tile / tilesX) * tileSize;
                    const int x1 = std::min(x0 + tileSize, width), y1 = std::min(y0 + tileSize, height);
                    // Every sample of the tile lies in [x0, x1] x [y0, y1] of the image plane.
                    const TileEntry entry = accel.entryFor(camera.frustumThrough(x0, y0, x1, y1));
                    const bool empty = accel.nothingAt(entry);
                    const Colour missed = options.aov == Aov::Colour ? accel.scene().image.background : Colour{};
                    for (int y = y0; y < y1; ++y) {
                        Colour sums[tileSize];
                        for (int x = x0; x < x1; ++x) {
                            const std::uint64_t pixel = static_cast<std::uint64_t>(y) * width + x;
                            Colour& sum = sums[x - x0];
                            for (int s = firstSample; s < endSample; ++s) {
                                if (empty) {  // the same sum the rays would give, without casting them
                                    sum += missed;
                                    ++rays;
                                    continue;
                                }
                                const PixelOffset at = samplePosition(pixel, s, spp);
                                const Ray ray = camera.rayThrough(x + at.x, y + at.y);
                                sum += options.aov == Aov::Colour ? shader.trace(ray, 0, rays, entry)
                                                                  : aovValue(accel, ray, options.aov, rays, entry);
                            }
                        }
                        store(static_cast<std::uint64_t>(y) * width + x0, sums, x1 - x0);
                    }
                    progress.advance(1);
                }
                rayCount.fetch_add(rays, std::memory_order_relaxed);
            });
        });
    }
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) throw Interrupted();
    if (stats) {
        stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        stats->rays = rayCount.load();
    }
}

}  // namespace

void renderPass(const SceneAccel& accel, const View& view, int firstSample, int endSample, Film& film,
                const RenderOptions& options, RenderStats* stats) {
    renderTiles(accel, view, firstSample, endSample, options, stats, [&](std::uint64_t pixel, const Colour* sums, int n) {
        float* out = &film.sum[3 * pixel];
        for (int i = 0; i < n; ++i, out += 3) {
            if (firstSample == 0) out[0] = out[1] = out[2] = 0;  // the film starts unset
            out[0] += static_cast<float>(sums[i].x);
            out[1] += static_cast<float>(sums[i].y);
            out[2] += static_cast<float>(sums[i].z);
        }
    });
    film.samples = (firstSample == 0 ? 0 : film.samples) + endSample - firstSample;
}

Image8 renderEncoded(const SceneAccel& accel, Encoding encoding, const RenderOptions& options, RenderStats* stats) {
    const View view = renderedView(accel.scene(), options.aov);
    const int spp = view.samplesPerPixel;
    Image8 image(view.width, view.height, encoding);
    // The float operations of Film::release() and writeImage, so that the codes are the same.
    const float scale = 1.0f / static_cast<float>(spp);
    renderTiles(accel, view, 0, spp, options, stats, [&](std::uint64_t pixel, const Colour* sums, int n) {
        float mean[3 * tileSize];
        for (int i = 0; i < n; ++i) {
            mean[3 * i] = static_cast<float>(sums[i].x);
            mean[3 * i + 1] = static_cast<float>(sums[i].y);
            mean[3 * i + 2] = static_cast<float>(sums[i].z);
        }
        if (spp > 1)
            for (int i = 0; i < 3 * n; ++i) mean[i] *= scale;
        encode8Bit(mean, &image.rgb[3 * pixel], 3 * static_cast<std::size_t>(n), encoding);
    });
    return image;
}

}  // namespace raycast
