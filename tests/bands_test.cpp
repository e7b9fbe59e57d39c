// Posters: a picture rendered in bands and streamed to the PNG writer is byte for byte the PNG of
// the picture rendered in one piece, whatever the band height, including bands that end inside
// one of the file's deflate bands; an unfinished stream leaves nothing behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "image/write_image.h"
#include "render/bands.h"
#include "render/tbb_tile_scheduler.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

std::string bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class Bands : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(testing::TempDir()) / ("raycast-bands-" + std::to_string(getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // The scene at width x height as one PNG and as PNGs of bands of each height in `bandRows`.
    void expectBandsMatchOnePiece(const std::string& sceneName, int width, int height, std::initializer_list<int> bandRows) {
        Scene scene = shippedScene(sceneName, width, height);
        scene.image.samples = 2;
        const SceneAccel accel(scene);
        TbbTileScheduler scheduler;
        const CpuRenderer renderer(accel, scheduler);
        const View view = sceneView(scene);
        const fs::path whole = dir_ / "whole.png";
        writeImage(renderer.renderEncoded(view, Encoding::Srgb, {}, nullptr), whole.string());
        for (int rows : bandRows) {
            const fs::path banded = dir_ / ("banded-" + std::to_string(rows) + ".png");
            ImageStream stream(banded.string(), width, height, Encoding::Srgb);
            int bands = 0;
            RenderStats stats;
            renderInBands(renderer, view, Encoding::Srgb, {}, rows, [&](const Image8& band) {
                ++bands;
                stream.write(band);
            }, &stats);
            stream.finish();
            EXPECT_EQ(bands, (height + rows - 1) / rows) << rows;
            EXPECT_GT(stats.rays, 0u);
            EXPECT_EQ(bytesOf(banded), bytesOf(whole)) << sceneName << " in bands of " << rows << " rows";
        }
    }

    fs::path dir_;
};

// 70 rows are one deflate band of the file, so every render band ends inside it.
TEST_F(Bands, SmallPictureInBandsIsTheOnePiecePng) { expectBandsMatchOnePiece("gallery.scene", 97, 70, {16, 32, 64}); }

// 5600 pixels wide, the file's deflate bands are 64 rows (a multiple of the tile rows): bands of
// 16 rows fill one in four pieces, bands of 128 rows hold two whole ones, 80 rows one and a part.
TEST_F(Bands, WidePictureInBandsIsTheOnePiecePng) {
    expectBandsMatchOnePiece("notes-example.scene", 5600, 150, {16, 80, 128});
}

TEST_F(Bands, BandRowsAreWholeTileRows) {
    EXPECT_EQ(bandRowsFor(32768, 64ull << 20), 672);   // 64 MiB of codes: 682 rows, cut to tiles
    EXPECT_EQ(bandRowsFor(1920, 64ull << 20), 11648);  // more than a 1080p picture: one band
    EXPECT_EQ(bandRowsFor(1'000'000, 1 << 20), 16);    // at least one row of tiles
}

TEST_F(Bands, AnUnfinishedStreamLeavesNoFile) {
    const fs::path out = dir_ / "poster.png";
    {
        ImageStream stream(out.string(), 8, 32, Encoding::Srgb);
        stream.write(Image8(8, 16, Encoding::Srgb));
    }  // destroyed before finish(): an interrupted render
    EXPECT_TRUE(fs::is_empty(dir_));
    ImageStream stream(out.string(), 8, 32, Encoding::Srgb);
    stream.write(Image8(8, 16, Encoding::Srgb));
    EXPECT_THROW(stream.finish(), Error);  // 16 of 32 rows
    EXPECT_THROW(stream.write(Image8(8, 32, Encoding::Srgb)), Error);  // past the last row
    EXPECT_THROW(ImageStream((dir_ / "poster.tga").string(), 8, 8, Encoding::Srgb), Error);
}

}  // namespace
}  // namespace raycast
