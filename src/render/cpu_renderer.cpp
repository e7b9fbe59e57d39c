#include "render/cpu_renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>

#include <tbb/enumerable_thread_specific.h>

#include "accel/tile_projection.h"
#include "image/srgb.h"
#include "render/camera.h"
#include "render/progress.h"
#include "render/sampler.h"
#include "render/shading.h"
#include "render/uninitialised_lanes.h"

namespace raycast {
namespace {

Colour aovValue(const SceneAccel& accel, const Ray& ray, Aov aov, std::uint64_t& rays, const TileEntry& entry,
                TraversalScratch& scratch) {
    ++rays;
    Hit hit;
    if (!accel.intersect(ray, 0.0, INFINITY, hit, entry, scratch)) return {};
    switch (aov) {
        case Aov::Normal: return 0.5 * (surfacePoint(accel, ray, hit, scratch).geometricNormal + Vec3{1, 1, 1});
        case Aov::Depth: return Vec3{1, 1, 1} * hit.surface.t;
        case Aov::Id: return objectIdColour(hit.object);
        case Aov::ObjectIndex: return Vec3{1, 1, 1} * (hit.object + 1.0);
        case Aov::Colour: break;
    }
    return {};
}

// A pass of samples [firstSample, endSample) over the tiles of a view: rendering a tile traces
// its pixels' samples; storing it hands each of its rows to `store(pixel, sums, n)` (the sums of
// pixels pixel ... pixel + n - 1 of one row), counts its rays and advances the progress bar.
template <class Store>
class PassTiles : public TileWork {
    static constexpr int lanes = 8;  // a packet's rays

public:
    PassTiles(const SceneAccel& accel, const View& view, const TileGrid& grid, int firstSample, int endSample,
              const RenderOptions& options, Progress& progress, Store& store)
        : accel_(accel), view_(view), camera_(view.camera, view.width, view.height), shader_(accel),
          firstSample_(firstSample), endSample_(endSample), options_(options), progress_(progress), store_(store),
          projection_(accel, {camera_.origin(), camera_.look(), camera_.horizontal(), camera_.vertical(), view.width, view.height},
                      {TileGrid::tileSize, grid.rowBegin(), grid.rowEnd()},
                      camera_.frustumThrough(0, grid.rowBegin(), view.width, grid.rowEnd()), packets_) {}

    TileCounts render(const Tile& tile, std::span<Colour> pixels) const override {
        TraversalScratch& scratch = scratch_.local();
        TileCounts counts;
        // Every sample of the tile lies in [x0, x1] x [y0, y1] of the image plane; a lens's rays
        // do not start at the pyramid's apex, so they enter at the root.
        const TileEntry entry = camera_.hasLens()
                                    ? rootEntry
                                    : accel_.entryFor(camera_.frustumThrough(tile.x0, tile.y0, tile.x1, tile.y1));
        const bool empty = !camera_.hasLens() && accel_.nothingAt(entry);
        if (empty) {  // the same sums the rays would give, without casting them
            const Colour missed = options_.aov == Aov::Colour ? accel_.scene().image.background : Colour{};
            for (int p = 0; p < tile.pixels(); ++p)
                for (int s = firstSample_; s < endSample_; ++s) pixels[p] += missed;
            counts.background = static_cast<std::uint64_t>(tile.pixels()) * (endSample_ - firstSample_);
        } else if (packets_) {
            renderPackets(tile, pixels, entry, scratch, counts);
        } else {
            forEachSample(tile, pixels, [&](const Ray& ray, Colour& sum, SampleId id) {
                sum += options_.aov == Aov::Colour ? shader_.trace(ray, 0, counts.rays, entry, scratch, id)
                                                   : aovValue(accel_, ray, options_.aov, counts.rays, entry, scratch);
            });
        }
        return counts;
    }

    // Calls sample(px, py, sum, id) for each primary sample of the tile, at image-plane point
    // (px, py): row by row, pixel by pixel, each pixel's samples in order, `sum` the pixel's in
    // `pixels`.
    template <class Sample>
    void forEachSamplePoint(const Tile& tile, std::span<Colour> pixels, Sample&& sample) const {
        Colour* sum = pixels.data();
        for (int y = tile.y0; y < tile.y1; ++y) {
            for (int x = tile.x0; x < tile.x1; ++x, ++sum) {
                const std::uint64_t pixel = static_cast<std::uint64_t>(y) * view_.width + x;
                const std::uint64_t pixelKey = keyed_ ? pixelPatternKey(pixel) : 0;
                for (int s = firstSample_; s < endSample_; ++s) {
                    const PixelOffset at = samplePosition(pixel, s, view_.samplesPerPixel);
                    sample(x + at.x, y + at.y, *sum, SampleId{pixelKey, s});
                }
            }
        }
    }

    // Calls sample(ray, sum, id) for each primary ray of the tile, in forEachSamplePoint's order.
    template <class Sample>
    void forEachSample(const Tile& tile, std::span<Colour> pixels, Sample&& sample) const {
        forEachSamplePoint(tile, pixels, [&](double px, double py, Colour& sum, SampleId id) {
            sample(camera_.rayThrough(px, py, lensPoint(id.pixelKey, id.sample)), sum, id);
        });
    }

    // The tile's primary rays 8 at a time, in forEachSample's order (each pixel's samples are
    // summed in the same order), through SceneAccel's packet queries, and their shadow rays
    // towards each light as packets (Shader::shadePacket), and a mirror's reflected rays;
    // refractions and the rest of reflections go alone.
    // The primary hits are found by projection (accel/tile_projection.h) where it takes the tile,
    // and a packet with a sample it leaves undecided is traced as before. Without the projection
    // the packets are filled straight from the camera (Camera::raysThrough, the rays of
    // rayThrough four at a time), with no copy of the tile's rays kept.
    void renderPackets(const Tile& tile, std::span<Colour> pixels, const TileEntry& entry, TraversalScratch& scratch,
                       TileCounts& counts) const {
        UninitialisedLanes<Ray, lanes> rayLanes;
        UninitialisedLanes<SampleId, lanes> idLanes;
        Ray (&rays)[lanes] = rayLanes.items;
        SampleId (&ids)[lanes] = idLanes.items;
        Colour* into[lanes];
        if (!projection_.enabled()) {  // packets_: a pinhole camera
            double px[lanes], py[lanes];
            int n = 0;
            const auto trace = [&] {
                camera_.raysThrough(px, py, n, rays);
                tracePacket(rays, ids, into, n, nullptr, nullptr, entry, scratch, counts);
                n = 0;
            };
            forEachSamplePoint(tile, pixels, [&](double x, double y, Colour& sum, SampleId id) {
                px[n] = x;
                py[n] = y;
                ids[n] = id;
                into[n] = &sum;
                if (++n == lanes) trace();
            });
            if (n > 0) trace();
            return;
        }
        TileSamples& own = samples_.local();
        own.rays.clear();
        own.into.clear();
        own.ids.clear();
        forEachSample(tile, pixels, [&](const Ray& ray, Colour& sum, SampleId id) {
            own.rays.push_back(ray);
            own.into.push_back(&sum);
            own.ids.push_back(id);
        });
        const std::size_t count = own.rays.size();
        own.hits.resize(count);
        own.answers.resize(count);
        const bool projected = projection_.nearestHits(tile.x0, tile.y0, tile.x1, tile.y1, own.rays,
                                                       endSample_ - firstSample_, own.hits, own.answers, own.buffers,
                                                       scratch);
        for (std::size_t first = 0; first < count; first += lanes) {
            const int n = static_cast<int>(std::min<std::size_t>(lanes, count - first));
            std::copy_n(&own.rays[first], n, rays);
            std::copy_n(&own.ids[first], n, ids);
            std::copy_n(&own.into[first], n, into);
            tracePacket(rays, ids, into, n, projected ? &own.hits[first] : nullptr,
                        projected ? &own.answers[first] : nullptr, entry, scratch, counts);
        }
    }

    // Lanes [0, n) of a packet (lanes n and up, a tile's last packet, are never read): their
    // hits, by the projection's `projectedHits` and `answers` when given and none undecided, or
    // by the packet query, shaded and added to the sums `into`.
    void tracePacket(const Ray (&rays)[lanes], const SampleId (&ids)[lanes], Colour* const (&into)[lanes], int n,
                     const Hit* projectedHits, const TileProjection::Answer* answers, const TileEntry& entry,
                     TraversalScratch& scratch, TileCounts& counts) const {
        UninitialisedLanes<Hit, lanes> hitLanes;
        UninitialisedLanes<Colour, lanes> colourLanes;
        Hit (&hits)[lanes] = hitLanes.items;
        Colour (&colours)[lanes] = colourLanes.items;
        unsigned found = 0;
        bool decided = projectedHits != nullptr;
        for (int i = 0; i < n && projectedHits; ++i) {
            hits[i] = projectedHits[i];
            found |= static_cast<unsigned>(answers[i] == TileProjection::Answer::found) << i;
            decided = decided && answers[i] != TileProjection::Answer::undecided;
        }
        if (!decided) found = accel_.intersect8(rays, (1u << n) - 1, 0.0, INFINITY, hits, entry, scratch);
        shader_.shadePacket(rays, hits, found, counts.rays, scratch, ids, colours);
        counts.rays += static_cast<unsigned>(n);
        for (int i = 0; i < n; ++i) *into[i] += found >> i & 1 ? colours[i] : accel_.scene().image.background;
    }

    void store(const Tile& tile, std::span<const Colour> pixels, const TileCounts& counts) override {
        const Colour* row = pixels.data();
        for (int y = tile.y0; y < tile.y1; ++y, row += tile.width())
            store_(static_cast<std::uint64_t>(y) * view_.width + tile.x0, row, tile.width());
        rays_.fetch_add(counts.rays, std::memory_order_relaxed);
        background_.fetch_add(counts.background, std::memory_order_relaxed);
        progress_.advance(1);
    }

    // The lens point of sample s: stratified with the pixel's samples, in a pattern of its own.
    DiscPoint lensPoint(std::uint64_t pixelKey, int s) const {
        if (!camera_.hasLens()) return {0, 0};
        return concentricDisc(stratifiedPoint(derivedPatternKey(pixelKey, lensPattern, 0), s, view_.samplesPerPixel));
    }

    std::uint64_t rays() const { return rays_.load(); }
    std::uint64_t background() const { return background_.load(); }

private:
    const SceneAccel& accel_;
    const View& view_;
    const Camera camera_;
    const Shader shader_;
    const int firstSample_, endSample_;
    const RenderOptions& options_;
    // Whether the tile's primary rays go in packets: colour without a lens (whose rays leave from
    // different points), and a scene whose kinds allow them (SceneAccel::packetQueries).
    const bool packets_ = options_.packets && options_.aov == Aov::Colour && !camera_.hasLens() &&
                          accel_.packetQueries();
    // Whether a sample's pixel pattern key is read: by a lens's points (lensPoint) and a disc
    // light's shadow points (Shader::discLight), its only readers. Without either, SampleId's
    // pixelKey is left 0 (its hash of each pixel was 2% of the notes-style render's instructions).
    const bool keyed_ = camera_.hasLens() || std::any_of(accel_.scene().lights.begin(), accel_.scene().lights.end(),
                                                         [](const Light& l) { return l.isDisc(); });
    Progress& progress_;
    Store& store_;
    // Each thread's, kept from tile to tile: the scheduler may render tiles on any thread.
    mutable tbb::enumerable_thread_specific<TraversalScratch> scratch_;
    // A tile's primary rays for renderPackets, with their pixels' sums, ids and hits.
    struct TileSamples {
        std::vector<Ray> rays;
        std::vector<Colour*> into;
        std::vector<SampleId> ids;
        std::vector<Hit> hits;
        std::vector<TileProjection::Answer> answers;
        TileProjection::Buffers buffers;
    };
    mutable tbb::enumerable_thread_specific<TileSamples> samples_;
    const TileProjection projection_;  // the primary hits by projection of the tiles of renderPackets
    std::atomic<std::uint64_t> rays_{0}, background_{0};
};

}  // namespace

template <class Store>
void CpuRenderer::renderTiles(const View& view, const TileGrid& grid, int firstSample, int endSample,
                              const RenderOptions& options, RenderStats* stats, Store&& store) const {
    const auto start = std::chrono::steady_clock::now();
    std::uint64_t rays = 0, background = 0;
    {
        Progress progress(static_cast<std::uint64_t>(grid.count()), options.progress);
        PassTiles<Store> work(accel_, view, grid, firstSample, endSample, options, progress, store);
        scheduler_.run(grid, work, options);
        rays = work.rays();
        background = work.background();
    }
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) throw Interrupted();
    if (stats) {
        stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        stats->rays = rays;
        stats->background = background;
    }
}

void CpuRenderer::renderPass(const View& view, int firstSample, int endSample, Film& film, const RenderOptions& options,
                             RenderStats* stats) const {
    renderTiles(view, TileGrid(view.width, view.height), firstSample, endSample, options, stats,
                [&](std::uint64_t pixel, const Colour* sums, int n) {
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

Image8 CpuRenderer::renderEncoded(const View& view, Encoding encoding, const RenderOptions& options,
                                  RenderStats* stats) const {
    return renderEncodedRows(view, 0, view.height, encoding, options, stats);
}

// Rows [rowBegin, rowEnd) of the view at all its samples: each tile row's means in floats, with
// the float operations of Film::release() (a float sum times 1 / samples), handed to
// `store(offset, means, n)`, offset the first pixel's index within the rows.
template <class Store>
void CpuRenderer::renderMeans(const View& view, int rowBegin, int rowEnd, const RenderOptions& options,
                              RenderStats* stats, Store&& store) const {
    const int spp = view.samplesPerPixel;
    const std::uint64_t first = static_cast<std::uint64_t>(rowBegin) * view.width;  // the band's first pixel
    const float scale = 1.0f / static_cast<float>(spp);
    renderTiles(view, TileGrid(view.width, view.height, rowBegin, rowEnd), 0, spp, options, stats,
                [&](std::uint64_t pixel, const Colour* sums, int n) {
        float mean[3 * TileGrid::tileSize];
        for (int i = 0; i < n; ++i) {
            mean[3 * i] = static_cast<float>(sums[i].x);
            mean[3 * i + 1] = static_cast<float>(sums[i].y);
            mean[3 * i + 2] = static_cast<float>(sums[i].z);
        }
        if (spp > 1)
            for (int i = 0; i < 3 * n; ++i) mean[i] *= scale;
        store(pixel - first, mean, n);
    });
}

Image8 CpuRenderer::renderEncodedRows(const View& view, int rowBegin, int rowEnd, Encoding encoding,
                                      const RenderOptions& options, RenderStats* stats) const {
    Image8 image(view.width, rowEnd - rowBegin, encoding);
    renderMeans(view, rowBegin, rowEnd, options, stats, [&](std::uint64_t offset, const float* mean, int n) {
        encode8Bit(mean, &image.rgb[3 * offset], 3 * static_cast<std::size_t>(n), encoding);
    });
    return image;
}

Image CpuRenderer::renderRows(const View& view, int rowBegin, int rowEnd, const RenderOptions& options,
                              RenderStats* stats) const {
    Image image;  // every pixel is stored once: no zeroing first
    image.width = view.width;
    image.height = rowEnd - rowBegin;
    image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
    renderMeans(view, rowBegin, rowEnd, options, stats, [&](std::uint64_t offset, const float* mean, int n) {
        std::copy(mean, mean + 3 * n, &image.rgb[3 * offset]);
    });
    return image;
}

}  // namespace raycast
