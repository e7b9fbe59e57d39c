// The two seams of the renderer (docs/architecture.md): a tile scheduler of another kind and a
// backend that only renders passes plug in without any change to the renderer, and give the
// same bytes as oneTBB's scheduler and the CPU renderer's own 8-bit path.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "render/cpu_renderer.h"
#include "render/renderer.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

// Works as a distributed scheduler would: "ranks" render the tiles dealt to them, in their own
// order, into buffers of their own, and the assembling rank stores them afterwards, in yet
// another order, while the tiles dealt to it are stored as soon as they are rendered.
class ScatteringScheduler : public TileScheduler {
public:
    explicit ScatteringScheduler(int ranks) : ranks_(ranks) {}

    void run(const TileGrid& grid, TileWork& work, const RenderOptions& options) override {
        struct Rendered {
            std::vector<Colour> pixels;
            TileCounts counts;
        };
        std::map<int, Rendered> remote;  // what ranks 1 and up would send to rank 0
        for (int rank = ranks_ - 1; rank >= 0; --rank) {
            for (int index = grid.count() - 1 - rank; index >= 0; index -= ranks_) {  // dealt cyclically, last first
                if (options.cancel && options.cancel->load()) return;
                const Tile tile = grid.tile(index);
                Rendered r{std::vector<Colour>(static_cast<std::size_t>(tile.pixels())), {}};
                r.counts = work.render(tile, r.pixels);
                if (rank == 0) work.store(tile, r.pixels, r.counts);
                else remote.emplace(index, std::move(r));
            }
        }
        for (auto& [index, r] : remote) work.store(grid.tile(index), r.pixels, r.counts);
        tilesRun += grid.count();
    }

    int tilesRun = 0;

private:
    int ranks_;
};

// A backend that can only render passes, by the CPU renderer's passes: its 8-bit pictures come
// from RenderBackend's own renderEncoded (a film, then encoded).
class PassOnlyBackend : public RenderBackend {
public:
    explicit PassOnlyBackend(const RenderBackend& inner) : inner_(inner) {}
    void renderPass(const View& view, int firstSample, int endSample, Film& film, const RenderOptions& options,
                    RenderStats* stats) const override {
        inner_.renderPass(view, firstSample, endSample, film, options, stats);
    }

private:
    const RenderBackend& inner_;
};

TEST(TileSchedulerSeam, AnotherSchedulerGivesTheSameFilmAndCounts) {
    for (const char* name : {"gallery.scene", "caffeine.scene"}) {
        Scene scene = shippedScene(name, 83, 47);  // tiles cut at the edges
        scene.image.samples = 3;
        const SceneAccel accel(scene);
        TbbTileScheduler tbb;
        ScatteringScheduler scattering(3);
        const CpuRenderer usual(accel, tbb), scattered(accel, scattering);
        const View view = sceneView(scene);
        for (Aov aov : {Aov::Colour, Aov::Id}) {
            RenderOptions options;
            options.aov = aov;
            RenderStats a, b;
            const Image expected = render(usual, view, options, &a), got = render(scattered, view, options, &b);
            EXPECT_TRUE(std::equal(got.rgb.begin(), got.rgb.end(), expected.rgb.begin(), expected.rgb.end())) << name;
            EXPECT_EQ(a.rays, b.rays) << name;
            EXPECT_EQ(a.background, b.background) << name;
        }
        EXPECT_EQ(scattering.tilesRun, 2 * TileGrid(83, 47).count());
    }
}

TEST(TileSchedulerSeam, CancellingStopsEveryScheduler) {
    const Scene scene = shippedScene("gallery.scene", 64, 48);
    const SceneAccel accel(scene);
    ScatteringScheduler scattering(2);
    const CpuRenderer renderer(accel, scattering);
    const std::atomic<bool> cancelled{true};
    RenderOptions options;
    options.cancel = &cancelled;
    Film film(64, 48);
    EXPECT_THROW(renderer.renderPass(sceneView(scene), 0, 1, film, options, nullptr), Interrupted);
}

TEST(RenderBackendSeam, APassOnlyBackendEncodesTheBytesOfTheCpuRenderer) {
    Scene scene = shippedScene("gallery.scene", 97, 61);
    scene.image.samples = 4;
    const SceneAccel accel(scene);
    TbbTileScheduler tbb;
    const CpuRenderer cpu(accel, tbb);
    const PassOnlyBackend passes(cpu);
    for (Encoding encoding : {Encoding::Srgb, Encoding::Linear}) {
        const Image8 fused = cpu.renderEncoded(sceneView(scene), encoding, {}, nullptr);
        const Image8 viaFilm = passes.renderEncoded(sceneView(scene), encoding, {}, nullptr);
        EXPECT_EQ(viaFilm.width, 97);
        EXPECT_EQ(viaFilm.encoding, encoding);
        EXPECT_TRUE(std::equal(fused.rgb.begin(), fused.rgb.end(), viaFilm.rgb.begin(), viaFilm.rgb.end()));
    }
}

}  // namespace
}  // namespace raycast
