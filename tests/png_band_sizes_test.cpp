// The PNG writer's bands (image/write_png.cpp: rows cut into bands of about 1 MiB, at least 64
// rows, each deflated on its own and joined by sync flushes and adler32_combine) at the sizes
// where the layout has edges: one pixel, one row, one column, odd widths, pictures shorter than
// one band, a band of exactly 64 rows and a last band of one row. libpng reads each back
// (readImage), checking every chunk's CRC and the stream's Adler-32, and every code must be the
// one written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>

#include <fmt/core.h>

#include "image/image.h"
#include "image/read_image.h"
#include "image/write_image.h"

namespace fs = std::filesystem;

namespace raycast {
namespace {

// Codes with runs and noise, so that deflate makes both matches and literals.
Image8 codes(int width, int height, unsigned seed) {
    Image8 image(width, height, Encoding::Linear);
    std::mt19937 rng(seed);
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
        image.rgb[i] = static_cast<std::uint8_t>(i / 97 % 5 * 51 + (rng() % 4 == 0 ? rng() % 256 : 0));
    return image;
}

TEST(PngBandSizes, EveryCodeReadsBackAtTheLayoutsEdges) {
    const fs::path dir = fs::temp_directory_path() / fmt::format("raycast-png-bands-{}", ::getpid());
    fs::create_directories(dir);
    // Width 8192: rows of 24,577 filtered bytes, so 1 MiB is 43 rows and a band takes the 64-row
    // floor: 129 rows are bands of 64, 64 and 1.
    const int sizes[][2] = {{1, 1}, {1, 7}, {7, 1}, {3, 63}, {333, 65}, {1001, 181}, {1921, 1081}, {8192, 64}, {8192, 129}};
    unsigned seed = 1;
    for (const auto& [width, height] : sizes) {
        const Image8 written = codes(width, height, seed++);
        const std::string path = (dir / fmt::format("{}x{}.png", width, height)).string();
        writeImage(written, path);
        const Image back = readImage(path);
        ASSERT_EQ(back.width, width);
        ASSERT_EQ(back.height, height);
        ASSERT_EQ(back.rgb.size(), written.rgb.size());
        std::size_t wrong = 0;
        for (std::size_t i = 0; i < written.rgb.size(); ++i)
            wrong += std::lround(back.rgb[i] * 255.0f) != written.rgb[i];
        EXPECT_EQ(wrong, 0u) << width << "x" << height;
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace raycast
