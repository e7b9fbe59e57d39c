// Posters: a picture rendered in bands and streamed to the PNG or EXR writer is byte for byte the
// file of the picture rendered in one piece, whatever the band height, including bands that end
// inside one of the file's deflate bands or EXR chunks; a band's floats and AOV layers are exactly
// those rows of the one-piece render's; an unfinished stream leaves nothing behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "image/write_image.h"
#include "render/bands.h"
#include "render/render_aov_layers.h"
#include "render/tbb_tile_scheduler.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

std::string bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A shipped scene at width x height and 2 samples a pixel, on the CPU.
struct OnCpu {
    OnCpu(const std::string& name, int width, int height)
        : scene(twoSamples(shippedScene(name, width, height))), accel(scene), renderer(accel, scheduler),
          view(sceneView(scene)) {}
    static Scene twoSamples(Scene scene) {
        scene.image.samples = 2;
        return scene;
    }
    Scene scene;
    SceneAccel accel;
    TbbTileScheduler scheduler;
    CpuRenderer renderer;
    View view;
};

class Bands : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(testing::TempDir()) / ("raycast-bands-" + std::to_string(getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // The scene at width x height as one PNG and as PNGs of bands of each height in `bandRows`.
    void expectBandsMatchOnePiece(const std::string& sceneName, int width, int height, std::initializer_list<int> bandRows) {
        const OnCpu setup(sceneName, width, height);
        const CpuRenderer& renderer = setup.renderer;
        const View& view = setup.view;
        const fs::path whole = dir_ / "whole.png";
        writeImage(renderer.renderEncoded(view, Encoding::Srgb, {}, nullptr), whole.string());
        for (int rows : bandRows) {
            const fs::path banded = dir_ / ("banded-" + std::to_string(rows) + ".png");
            ImageStream stream(banded.string(), width, height, PictureKind::Codes, Encoding::Srgb);
            int bands = 0;
            RenderStats stats;
            renderInBands(height, rows, {}, [&](int y0, int y1, const RenderOptions& o, RenderStats* s) {
                ++bands;
                stream.write(renderer.renderEncodedRows(view, y0, y1, Encoding::Srgb, o, s));
            }, &stats);
            stream.finish();
            EXPECT_EQ(bands, (height + rows - 1) / rows) << rows;
            EXPECT_GT(stats.rays, 0u);
            EXPECT_EQ(bytesOf(banded), bytesOf(whole)) << sceneName << " in bands of " << rows << " rows";
        }
    }

    // The scene at width x height, 2 spp, as one EXR (colour alone, or all AOV layers) and as EXRs
    // of bands of each height in `bandRows`; each band's floats and layers are exactly those rows
    // of the one-piece render's.
    void expectExrBandsMatchOnePiece(const std::string& sceneName, int width, int height, std::initializer_list<int> bandRows) {
        const OnCpu setup(sceneName, width, height);
        const CpuRenderer& renderer = setup.renderer;
        const View& view = setup.view;
        const Image colour = render(renderer, view);
        const AovLayers layers = renderAovLayers(renderer, view);
        writeImage(colour, (dir_ / "whole.exr").string());
        writeImage(layers, (dir_ / "whole-all.exr").string());
        const std::size_t w = static_cast<std::size_t>(width);
        for (int rows : bandRows) {
            const fs::path banded = dir_ / ("banded-" + std::to_string(rows) + ".exr"),
                           bandedAll = dir_ / ("banded-all-" + std::to_string(rows) + ".exr");
            ImageStream stream(banded.string(), width, height, PictureKind::Floats), all(bandedAll.string(), width,
                                                                                         height, PictureKind::Layers);
            int bands = 0;
            renderInBands(height, rows, {}, [&](int y0, int y1, const RenderOptions& o, RenderStats* s) {
                ++bands;
                const Image band = renderer.renderRows(view, y0, y1, o, s);
                ASSERT_EQ(band.height, y1 - y0);
                EXPECT_TRUE(std::equal(band.rgb.begin(), band.rgb.end(), colour.rgb.begin() + 3 * w * y0))
                    << "floats of rows " << y0 << " to " << y1;
                const AovLayers l = renderAovLayerRows(renderer, view, y0, y1, o, nullptr);
                EXPECT_TRUE(std::equal(l.colour.rgb.begin(), l.colour.rgb.end(), layers.colour.rgb.begin() + 3 * w * y0));
                EXPECT_TRUE(std::equal(l.normal.rgb.begin(), l.normal.rgb.end(), layers.normal.rgb.begin() + 3 * w * y0));
                EXPECT_TRUE(std::equal(l.depth.begin(), l.depth.end(), layers.depth.begin() + w * y0));
                EXPECT_TRUE(std::equal(l.id.begin(), l.id.end(), layers.id.begin() + w * y0));
                stream.write(band);
                all.write(l);
            }, nullptr);
            stream.finish();
            all.finish();
            EXPECT_EQ(bands, (height + rows - 1) / rows);
            EXPECT_EQ(bytesOf(banded), bytesOf(dir_ / "whole.exr")) << sceneName << " in bands of " << rows << " rows";
            EXPECT_EQ(bytesOf(bandedAll), bytesOf(dir_ / "whole-all.exr")) << sceneName << " in bands of " << rows;
        }
    }

    fs::path dir_;
};

// OpenEXR's ZIP chunks are 16 rows: bands of 16 rows are one chunk each, bands of 48 three, and
// the last band of 70 rows (6 rows) ends inside a chunk.
TEST_F(Bands, PictureInBandsIsTheOnePieceExr) { expectExrBandsMatchOnePiece("gallery.scene", 97, 70, {16, 48, 64}); }

// 70 rows are one deflate band of the file, so every render band ends inside it.
TEST_F(Bands, SmallPictureInBandsIsTheOnePiecePng) { expectBandsMatchOnePiece("gallery.scene", 97, 70, {16, 32, 64}); }

// 5600 pixels wide, the file's deflate bands are 64 rows (a multiple of the tile rows): bands of
// 16 rows fill one in four pieces, bands of 128 rows hold two whole ones, 80 rows one and a part.
TEST_F(Bands, WidePictureInBandsIsTheOnePiecePng) {
    expectBandsMatchOnePiece("notes-example.scene", 5600, 150, {16, 80, 128});
}

TEST_F(Bands, BandRowsAreWholeTileRows) {
    EXPECT_EQ(bandRowsFor(32768 * 3, 64ull << 20), 672);    // 64 MiB of codes: 682 rows, cut to tiles
    EXPECT_EQ(bandRowsFor(1920 * 3, 64ull << 20), 11648);   // more than a 1080p picture: one band
    EXPECT_EQ(bandRowsFor(1'000'000 * 3, 1 << 20), 16);     // at least one row of tiles
    EXPECT_EQ(bandRowsFor(32768 * 12, 64ull << 20), 160);   // 64 MiB of floats
}

TEST_F(Bands, AnUnfinishedStreamLeavesNoFile) {
    const fs::path out = dir_ / "poster.png";
    {
        ImageStream stream(out.string(), 8, 32, PictureKind::Codes);
        stream.write(Image8(8, 16, Encoding::Srgb));
    }  // destroyed before finish(): an interrupted render
    EXPECT_TRUE(fs::is_empty(dir_));
    ImageStream stream(out.string(), 8, 32, PictureKind::Codes);
    stream.write(Image8(8, 16, Encoding::Srgb));
    EXPECT_THROW(stream.finish(), Error);  // 16 of 32 rows
    EXPECT_THROW(stream.write(Image8(8, 32, Encoding::Srgb)), Error);  // past the last row
    EXPECT_THROW(ImageStream((dir_ / "poster.tga").string(), 8, 8, PictureKind::Codes), Error);
    EXPECT_THROW(ImageStream((dir_ / "poster.png").string(), 8, 8, PictureKind::Floats), Error);  // PNG: codes
    EXPECT_THROW(ImageStream((dir_ / "poster.exr").string(), 8, 8, PictureKind::Codes), Error);   // EXR: floats
}

TEST_F(Bands, AnUnfinishedExrStreamLeavesNoFile) {
    for (const PictureKind kind : {PictureKind::Floats, PictureKind::Layers}) {
        const fs::path out = dir_ / "poster.exr";
        {
            ImageStream stream(out.string(), 8, 32, kind);
            if (kind == PictureKind::Floats)
                stream.write(Image(8, 16));
            else
                stream.write(AovLayers{Image(8, 16), Image(8, 16), std::vector<float>(128), std::vector<std::uint32_t>(128)});
        }  // destroyed before finish(): an interrupted render
        EXPECT_TRUE(fs::is_empty(dir_));
        ImageStream stream(out.string(), 8, 32, kind);
        EXPECT_THROW(stream.write(Image8(8, 16, Encoding::Srgb)), Error);  // codes to an EXR
        EXPECT_THROW(stream.finish(), Error);                              // 0 of 32 rows
    }
}

}  // namespace
}  // namespace raycast
