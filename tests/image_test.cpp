// Image encoding, writers, readers and PSNR (src/image).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/core.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "core/error.h"
#include "image/image.h"
#include "image/psnr.h"
#include "image/read_image.h"
#include "image/srgb.h"
#include "image/write_image.h"

namespace fs = std::filesystem;

namespace raycast {
namespace {

// The IEC 61966-2-1 formula written out independently of the library, clipped and rounded.
int referenceSrgb8(float x) {
    double v = std::isnan(x) ? 0.0 : std::clamp(static_cast<double>(x), 0.0, 1.0);
    double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
    return static_cast<int>(std::round(255.0 * s));
}

TEST(SrgbTest, FormulaAtKnownPoints) {
    EXPECT_DOUBLE_EQ(srgbFromLinear(0.0), 0.0);
    EXPECT_NEAR(srgbFromLinear(1.0), 1.0, 1e-12);
    EXPECT_NEAR(srgbFromLinear(0.002), 12.92 * 0.002, 1e-15);
    EXPECT_NEAR(srgbFromLinear(0.5), 0.735357, 1e-6);
}

TEST(SrgbTest, TableMatchesFormulaOnADenseGrid) {
    constexpr int kSteps = 1 << 22;
    int mismatches = 0;
    for (int i = 0; i <= kSteps; ++i) {
        float x = static_cast<float>(i) / kSteps;
        if (srgb8FromLinear(x) != referenceSrgb8(x) && ++mismatches <= 5)
            ADD_FAILURE() << "x = " << x << ": table " << int(srgb8FromLinear(x)) << ", formula "
                          << referenceSrgb8(x);
    }
    EXPECT_EQ(mismatches, 0);
}

TEST(SrgbTest, TableMatchesFormulaAroundEveryCodeBoundary) {
    for (int k = 1; k < 256; ++k) {
        double y = (k - 0.5) / 255.0;
        double inverse = y <= 0.04045 ? y / 12.92 : std::pow((y + 0.055) / 1.055, 2.4);
        float x = static_cast<float>(inverse);
        for (int i = 0; i < 64; ++i) x = std::nextafter(x, -1.0f);
        for (int i = 0; i < 128; ++i, x = std::nextafter(x, 2.0f))
            ASSERT_EQ(srgb8FromLinear(x), referenceSrgb8(x)) << "x = " << x << " near code " << k;
    }
}

TEST(SrgbTest, TableMatchesFormulaOnRandomFloats) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::uint32_t> bits(0, 0x3f800000);  // every float in [0,1]
    for (int i = 0; i < 1'000'000; ++i) {
        float x = std::bit_cast<float>(bits(rng));
        ASSERT_EQ(srgb8FromLinear(x), referenceSrgb8(x)) << "x = " << x;
    }
}

TEST(SrgbTest, ClipsAndMapsNanToZero) {
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(srgb8FromLinear(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(srgb8FromLinear(-std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(srgb8FromLinear(-inf), 0);
    EXPECT_EQ(srgb8FromLinear(-0.5f), 0);
    EXPECT_EQ(srgb8FromLinear(-0.0f), 0);
    EXPECT_EQ(srgb8FromLinear(std::numeric_limits<float>::denorm_min()), 0);
    EXPECT_EQ(srgb8FromLinear(1.0f), 255);
    EXPECT_EQ(srgb8FromLinear(1.5f), 255);
    EXPECT_EQ(srgb8FromLinear(inf), 255);
    EXPECT_EQ(srgb8FromLinear(0.5f), 188);
    EXPECT_EQ(srgb8FromLinear(0.18f), 118);
}

TEST(SrgbTest, LinearQuantisationRoundsAndClips) {
    EXPECT_EQ(quantise8(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(quantise8(-1.0f), 0);
    EXPECT_EQ(quantise8(0.0f), 0);
    EXPECT_EQ(quantise8(0.5f), 128);  // 127.5 rounds up
    EXPECT_EQ(quantise8(std::nextafter(127.5f / 255, 0.0f)), 127);
    EXPECT_EQ(quantise8(1.0f / 255), 1);
    EXPECT_EQ(quantise8(1.0f), 255);
    EXPECT_EQ(quantise8(7.0f), 255);
}

TEST(SrgbTest, Encode8BitFollowsTheEncoding) {
    Image image(2, 1);
    image.set(0, 0, {0.5, 0.18, 2.0});
    image.set(1, 0, {-1.0, 0.0, 1.0});
    EXPECT_EQ(encode8Bit(image, Encoding::Srgb),
              (std::vector<std::uint8_t>{188, 118, 255, 0, 0, 255}));
    EXPECT_EQ(encode8Bit(image, Encoding::Linear),
              (std::vector<std::uint8_t>{128, 46, 255, 0, 0, 255}));
}

TEST(ImageFormatTest, ChosenByExtensionIgnoringCase) {
    EXPECT_EQ(formatForPath("a.png"), ImageFormat::Png);
    EXPECT_EQ(formatForPath("dir.x/a.PNG"), ImageFormat::Png);
    EXPECT_EQ(formatForPath("a.Tga"), ImageFormat::Tga);
    EXPECT_EQ(formatForPath("/tmp/a.ppm"), ImageFormat::Ppm);
    EXPECT_EQ(formatForPath("a.b.PFM"), ImageFormat::Pfm);
    EXPECT_EQ(formatForPath("a.jpg"), ImageFormat::Jpeg);
    EXPECT_EQ(formatForPath("a.JPEG"), ImageFormat::Jpeg);
}

TEST(ImageFormatTest, UnknownOrMissingExtensionListsTheSupportedOnes) {
    try {
        formatForPath("out/render.gif");
        FAIL() << "no error for .gif";
    } catch (const Error& e) {
        std::string m = e.message();
        EXPECT_NE(m.find("out/render.gif"), std::string::npos) << m;
        EXPECT_NE(m.find(".gif"), std::string::npos) << m;
        EXPECT_NE(m.find(".png, .tga, .ppm, .pfm, .jpg"), std::string::npos) << m;
    }
    EXPECT_THROW(formatForPath("render"), Error);
    EXPECT_THROW(formatForPath("render.png/"), Error);
    EXPECT_THROW(formatForPath("dir.png/render"), Error);
}

// A fresh folder under the system temporary directory per test, removed afterwards.
class TempFolder : public testing::Test {
protected:
    void SetUp() override {
        const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() / fmt::format("raycast_image_test_{}_{}_{}", ::getpid(),
                                                       test->test_suite_name(), test->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(dir_, ec);
    }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir_))
            names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    static std::string slurp(const std::string& p) {
        std::ifstream in(p, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), {}};
    }
    static void spit(const std::string& p, const std::string& bytes) {
        std::ofstream(p, std::ios::binary) << bytes;
    }

    fs::path dir_;
};

// 2x2: red, green / blue, white, in linear values that land on distinct 8-bit codes.
Image twoByTwo() {
    Image image(2, 2);
    image.set(0, 0, {1.0, 0.0, 0.0});
    image.set(1, 0, {0.0, 1.0, 0.5});
    image.set(0, 1, {0.0, 0.0, 1.0});
    image.set(1, 1, {1.0, 1.0, 1.0});
    return image;
}

std::string bytes(std::initializer_list<int> values) {
    std::string s;
    for (int v : values) s.push_back(static_cast<char>(v));
    return s;
}

class ImageWriteTest : public TempFolder {};

TEST_F(ImageWriteTest, TgaHeaderAndTopDownBgrPixels) {
    writeImage(twoByTwo(), path("a.tga"));
    std::string expected = bytes({0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2, 0, 24, 0x20});
    expected += bytes({0, 0, 255, /**/ 188, 255, 0, /**/ 255, 0, 0, /**/ 255, 255, 255});
    EXPECT_EQ(slurp(path("a.tga")), expected);
}

TEST_F(ImageWriteTest, PpmHeaderAndRgbPixels) {
    writeImage(twoByTwo(), path("a.ppm"), Encoding::Linear);
    std::string expected = "P6\n2 2\n255\n";
    expected += bytes({255, 0, 0, /**/ 0, 255, 128, /**/ 0, 0, 255, /**/ 255, 255, 255});
    EXPECT_EQ(slurp(path("a.ppm")), expected);
}

TEST_F(ImageWriteTest, EightBitPicturesWriteTheSameFilesAsTheirFloats) {
    for (Encoding encoding : {Encoding::Srgb, Encoding::Linear}) {
        const Image floats = twoByTwo();
        Image8 codes(2, 2, encoding);
        const std::vector<std::uint8_t> encoded = encode8Bit(floats, encoding);
        std::copy(encoded.begin(), encoded.end(), codes.rgb.begin());
        for (const char* name : {"a.png", "a.tga", "a.ppm"}) {
            writeImage(floats, path(std::string("f-") + name), encoding);
            writeImage(codes, path(std::string("c-") + name));
            EXPECT_EQ(slurp(path(std::string("f-") + name)), slurp(path(std::string("c-") + name))) << name;
        }
    }
    Image8 codes(2, 2, Encoding::Linear);
    EXPECT_THROW(writeImage(codes, path("a.pfm")), Error);  // the floats are gone
    EXPECT_FALSE(fs::exists(path("a.pfm")));
}

TEST_F(ImageWriteTest, PfmStoresRowsBottomUpAsLittleEndianFloats) {
    Image image(1, 2);
    image.set(0, 0, {1.0, 2.0, 3.0});    // top row
    image.set(0, 1, {-0.5, 0.25, 8.0});  // bottom row, stored first
    writeImage(image, path("a.pfm"));
    std::string data = slurp(path("a.pfm"));
    const std::string header = "PF\n1 2\n-1.0\n";
    ASSERT_EQ(data.size(), header.size() + 6 * 4);
    EXPECT_EQ(data.substr(0, header.size()), header);
    const float expected[] = {-0.5f, 0.25f, 8.0f, 1.0f, 2.0f, 3.0f};
    for (int i = 0; i < 6; ++i) {
        std::uint32_t bits = std::bit_cast<std::uint32_t>(expected[i]);
        for (int b = 0; b < 4; ++b)
            EXPECT_EQ(static_cast<std::uint8_t>(data[header.size() + 4 * i + b]),
                      static_cast<std::uint8_t>(bits >> (8 * b)))
                << "float " << i << " byte " << b;
    }
}

// A picture of many PNG bands: about 1 MiB of rows each (write_png.cpp), so three here.
Image8 manyBands() {
    Image8 codes(1003, 811, Encoding::Linear);
    std::mt19937 rng(9);
    for (std::size_t i = 0; i < codes.rgb.size(); ++i) codes.rgb[i] = static_cast<std::uint8_t>(i / 600 % 7 * 37 + rng() % 3);
    return codes;
}

TEST_F(ImageWriteTest, PngOfManyBandsReadsBackEveryCode) {
    // The writer's parallel bands must join into one stream whose every code reads back, from
    // floats and from 8-bit codes alike.
    const Image8 codes = manyBands();
    Image floats(codes.width, codes.height);
    for (std::size_t i = 0; i < codes.rgb.size(); ++i) floats.rgb[i] = codes.rgb[i] / 255.0f;
    writeImage(codes, path("c.png"));
    writeImage(floats, path("f.png"), Encoding::Linear);
    EXPECT_TRUE(slurp(path("c.png")) == slurp(path("f.png")));  // not EXPECT_EQ: no dump of 100 kB
    const Image back = readImage(path("c.png"));
    ASSERT_EQ(back.rgb.size(), codes.rgb.size());
    for (std::size_t i = 0; i < codes.rgb.size(); ++i)
        ASSERT_EQ(std::lround(back.rgb[i] * 255.0f), codes.rgb[i]) << "value " << i;
}

// The same picture is the same file whatever the cores: under mpirun, which binds a rank to one
// core, a render's PNG must equal the plain render's.
TEST_F(ImageWriteTest, PngBytesDependOnThePictureAloneNotOnTheCores) {
    const Image8 codes = manyBands();
    for (int threads : {1, 2, 3, 8}) {
        tbb::task_arena arena(threads);
        arena.execute([&] { writeImage(codes, path(fmt::format("t{}.png", threads))); });
    }
    const std::string one = slurp(path("t1.png"));
    for (int threads : {2, 3, 8}) EXPECT_TRUE(slurp(path(fmt::format("t{}.png", threads))) == one) << threads << " threads";
}

TEST_F(ImageWriteTest, JpegIsCloseToThePictureAndFollowsTheQuality) {
    // A smooth picture (JPEG's strength) with one sharp edge.
    Image image(160, 96);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            image.set(x, y, {x / 160.0, y / 96.0, x < 80 ? 0.2 : 0.9});
    writeImage(image, path("fine.jpg"), Encoding::Linear);
    writeImage(image, path("coarse.jpg"), Encoding::Linear, WriteOptions{20});
    const Image fine = readImage(path("fine.jpg"));
    ASSERT_EQ(fine.width, 160);
    ASSERT_EQ(fine.height, 96);
    Image codes = image;  // what the 8-bit codes hold
    for (float& v : codes.rgb) v = std::round(v * 255.0f) / 255.0f;
    EXPECT_GT(psnr(fine, codes), 38.0);  // quality 92 (the default)
    EXPECT_LT(psnr(readImage(path("coarse.jpg")), codes), psnr(fine, codes));
    EXPECT_LT(fs::file_size(path("coarse.jpg")), fs::file_size(path("fine.jpg")));
    EXPECT_EQ(entries(), (std::vector<std::string>{"coarse.jpg", "fine.jpg"}));  // no temporary left
}

TEST_F(ImageWriteTest, JpegTooLargeForTheFormatIsAnErrorAndLeavesNothing) {
    Image8 wide(70000, 1, Encoding::Srgb);
    EXPECT_THROW(writeImage(wide, path("wide.jpg")), Error);
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageWriteTest, PfmRoundTripIsExactAndUnclipped) {
    Image image(5, 3);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> value(-2.0f, 40.0f);
    for (float& v : image.rgb) v = value(rng);
    image.rgb[0] = 1e-30f;
    image.rgb[1] = std::numeric_limits<float>::infinity();
    writeImage(image, path("a.pfm"));
    Image back = readImage(path("a.pfm"));
    ASSERT_EQ(back.width, 5);
    ASSERT_EQ(back.height, 3);
    EXPECT_EQ(back.rgb, image.rgb);
}

TEST_F(ImageWriteTest, PngRoundTripWithLinearEncodingIsWithinOneCode) {
    Image image(17, 9);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    for (float& v : image.rgb) v = value(rng);
    image.rgb[0] = -3.0f;  // clipped
    image.rgb[1] = 9.0f;
    writeImage(image, path("a.png"), Encoding::Linear);
    Image back = readImage(path("a.png"));
    ASSERT_EQ(back.width, 17);
    ASSERT_EQ(back.height, 9);
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
        ASSERT_NEAR(back.rgb[i], std::clamp(image.rgb[i], 0.0f, 1.0f), 0.5f / 255 + 1e-6f) << i;
}

TEST_F(ImageWriteTest, PngWithSrgbEncodingReadsBackTheEncodedCodes) {
    Image image = twoByTwo();
    image.set(1, 1, {0.18, 0.5, 0.002});
    writeImage(image, path("a.PNG"));
    Image back = readImage(path("a.PNG"));
    ASSERT_EQ(back.rgb.size(), image.rgb.size());
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
        EXPECT_EQ(back.rgb[i], srgb8FromLinear(image.rgb[i]) / 255.0f) << i;
}

TEST_F(ImageWriteTest, MissingFolderThrowsAndLeavesNothing) {
    std::string target = path("missing/a.png");
    try {
        writeImage(twoByTwo(), target);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find(target), std::string::npos) << e.message();
        EXPECT_NE(e.message().find("No such file or directory"), std::string::npos) << e.message();
    }
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageWriteTest, OnlyTheDestinationRemainsAfterSuccess) {
    for (const char* name : {"a.png", "b.tga", "c.ppm", "d.pfm"})
        writeImage(twoByTwo(), path(name));
    EXPECT_EQ(entries(), (std::vector<std::string>{"a.png", "b.tga", "c.ppm", "d.pfm"}));
}

TEST_F(ImageWriteTest, NewFilesGetTheUsualPermissions) {
    writeImage(twoByTwo(), path("a.png"));
    mode_t mask = ::umask(0);
    ::umask(mask);
    EXPECT_EQ(fs::status(path("a.png")).permissions(), static_cast<fs::perms>(0666 & ~mask));
}

TEST_F(ImageWriteTest, TemporaryIsRemovedWhenEncodingFails) {
    EXPECT_THROW(writeImage(Image(70000, 1), path("wide.tga")), Error);  // TGA holds 65535 a side
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageWriteTest, TemporaryIsRemovedWhenTheRenameFails) {
    fs::create_directory(path("taken.png"));
    EXPECT_THROW(writeImage(twoByTwo(), path("taken.png")), Error);
    EXPECT_EQ(entries(), std::vector<std::string>{"taken.png"});
    EXPECT_TRUE(fs::is_directory(path("taken.png")));
}

TEST_F(ImageWriteTest, ExistingDestinationIsReplacedByRename) {
    spit(path("a.ppm"), "old contents");
    fs::create_hard_link(path("a.ppm"), path("link"));
    writeImage(twoByTwo(), path("a.ppm"));
    EXPECT_EQ(slurp(path("a.ppm")).substr(0, 3), "P6\n");
    // A rename swaps in a new file; the old one, still reachable through the link, is untouched,
    // so no reader ever saw a half-written destination.
    EXPECT_EQ(slurp(path("link")), "old contents");
    EXPECT_EQ(entries(), (std::vector<std::string>{"a.ppm", "link"}));
}

TEST_F(ImageWriteTest, FailedWriteKeepsTheExistingDestination) {
    spit(path("a.tga"), "old contents");
    EXPECT_THROW(writeImage(Image(70000, 1), path("a.tga")), Error);
    EXPECT_EQ(slurp(path("a.tga")), "old contents");
    EXPECT_EQ(entries(), std::vector<std::string>{"a.tga"});
}

TEST_F(ImageWriteTest, RejectsEmptyImagesAndUnknownFormats) {
    EXPECT_THROW(writeImage(Image(), path("a.png")), Error);
    EXPECT_THROW(writeImage(twoByTwo(), path("a.gif")), Error);
    EXPECT_TRUE(entries().empty());
}

class ImageCheckWritableTest : public TempFolder {};

TEST_F(ImageCheckWritableTest, AcceptsAWritableFolderAndAnExistingFile) {
    EXPECT_NO_THROW(checkWritable(path("a.png")));
    spit(path("b.pfm"), "x");
    EXPECT_NO_THROW(checkWritable(path("b.pfm")));
}

TEST_F(ImageCheckWritableTest, RejectsWhatCannotBeWritten) {
    auto messageOf = [](const std::string& p) {
        try {
            checkWritable(p);
        } catch (const Error& e) {
            return e.message();
        }
        return std::string("no error");
    };
    EXPECT_NE(messageOf(path("a.gif")).find("supported"), std::string::npos);
    EXPECT_NE(messageOf(path("missing/a.png")).find("does not exist"), std::string::npos);
    fs::create_directory(path("d.png"));
    EXPECT_NE(messageOf(path("d.png")).find("is a directory"), std::string::npos);
    spit(path("file"), "x");
    EXPECT_NE(messageOf(path("file/a.png")).find("not a folder"), std::string::npos);
}

TEST_F(ImageCheckWritableTest, RejectsAReadOnlyFolder) {
    if (::geteuid() == 0) GTEST_SKIP() << "root may write anywhere";
    fs::create_directory(path("ro"));
    fs::permissions(path("ro"), fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(checkWritable(path("ro/a.png")), Error);
    fs::permissions(path("ro"), fs::perms::owner_all);
}

class ImageReadTest : public TempFolder {};

TEST_F(ImageReadTest, GreyscalePfm) {
    std::string data = "Pf\n2 1\n-1.0\n";
    for (float v : {0.25f, 3.0f}) {
        auto bits = std::bit_cast<std::uint32_t>(v);
        for (int b = 0; b < 4; ++b) data.push_back(static_cast<char>(bits >> (8 * b)));
    }
    spit(path("g.pfm"), data);
    Image image = readImage(path("g.pfm"));
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 1);
    EXPECT_EQ(image.rgb, (Image::Buffer{0.25f, 0.25f, 0.25f, 3.0f, 3.0f, 3.0f}));
}

TEST_F(ImageReadTest, BigEndianPfmIsScaled) {
    std::string data = "PF\n1 1\n2.0\n";
    for (float v : {0.25f, 1.0f, -3.0f}) {
        auto bits = std::bit_cast<std::uint32_t>(v);
        for (int b = 3; b >= 0; --b) data.push_back(static_cast<char>(bits >> (8 * b)));
    }
    spit(path("be.pfm"), data);
    EXPECT_EQ(readImage(path("be.pfm")).rgb, (Image::Buffer{0.5f, 2.0f, -6.0f}));
}

// 2x2 8-bit greyscale PNG with samples 0, 51 / 204, 255 (made with Python's zlib).
const std::string kGreyPng =
    bytes({0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
           0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x00, 0x00, 0x00, 0x00, 0x57,
           0xdd, 0x52, 0xf8, 0x00, 0x00, 0x00, 0x0e, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60,
           0x30, 0x66, 0x38, 0xf3, 0x1f, 0x00, 0x03, 0x69, 0x01, 0xff, 0x00, 0xcf, 0x9f, 0x1d, 0x00,
           0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82});

// 1x1 16-bit RGBA PNG with samples 0, 32768, 65535 and alpha 1234.
const std::string kRgba16Png =
    bytes({0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
           0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x10, 0x06, 0x00, 0x00, 0x00, 0x4f,
           0x85, 0x18, 0xca, 0x00, 0x00, 0x00, 0x11, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60,
           0x60, 0x68, 0x60, 0xf8, 0xff, 0x9f, 0xe5, 0x12, 0x00, 0x0a, 0xdc, 0x03, 0x55, 0x39, 0xff,
           0x3f, 0x6c, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82});

TEST_F(ImageReadTest, GreyscalePngIsReplicated) {
    spit(path("g.png"), kGreyPng);
    Image image = readImage(path("g.png"));
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 2);
    EXPECT_EQ(image.at(1, 0).y, 51.0f / 255);
    EXPECT_EQ(image.at(0, 1).z, 204.0f / 255);
    EXPECT_EQ(image.rgb[3], image.rgb[5]);
}

TEST_F(ImageReadTest, SixteenBitRgbaPngDropsAlpha) {
    spit(path("c.png"), kRgba16Png);
    Image image = readImage(path("c.png"));
    EXPECT_EQ(image.rgb, (Image::Buffer{0.0f, 32768.0f / 65535, 1.0f}));
}

TEST_F(ImageReadTest, MalformedFilesAreErrorsNamingThePath) {
    std::string png = kGreyPng;
    std::string badCrc = png;
    badCrc[45] ^= 0x40;  // inside IDAT
    std::string pfm = "PF\n2 2\n-1.0\n" + std::string(48, '\0');
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"empty.png", ""},
        {"garbage.png", "hello, world"},
        {"truncated.png", png.substr(0, 50)},
        {"header-only.png", png.substr(0, 33)},
        {"bad-crc.png", badCrc},
        {"truncated.pfm", pfm.substr(0, pfm.size() - 1)},
        {"bad-width.pfm", "PF\nx 2\n-1.0\n" + std::string(48, '\0')},
        {"zero.pfm", "PF\n0 2\n-1.0\n"},
        {"huge.pfm", "PF\n100000 100000\n-1.0\n"},
        {"zero-scale.pfm", "PF\n2 2\n0\n" + std::string(48, '\0')},
        {"no-scale.pfm", "PF\n2 2"},
        {"negative.pfm", "PF\n-2 2\n-1.0\n" + std::string(48, '\0')},
    };
    for (const auto& [name, data] : cases) {
        spit(path(name), data);
        try {
            readImage(path(name));
            ADD_FAILURE() << name << ": no error";
        } catch (const Error& e) {
            EXPECT_NE(e.message().find(path(name)), std::string::npos) << e.message();
        }
    }
    EXPECT_THROW(readImage(path("absent.png")), Error);
}

TEST(PsnrTest, IdenticalImagesAreInfinitelyClose) {
    Image a = twoByTwo();
    EXPECT_EQ(psnr(a, a), std::numeric_limits<double>::infinity());
}

TEST(PsnrTest, KnownDifferences) {
    Image a(2, 2), b(2, 2);
    for (float& v : b.rgb) v = 0.1f;
    EXPECT_NEAR(psnr(a, b), 20.0, 1e-5);  // MSE 0.01
    Image c(2, 2);
    c.rgb[4] = 0.5f;  // one channel of twelve: MSE 0.25 / 12
    EXPECT_NEAR(psnr(a, c), 10.0 * std::log10(48.0), 1e-12);
}

TEST(PsnrTest, DifferentSizesAreAnError) {
    EXPECT_THROW(psnr(Image(2, 2), Image(2, 3)), Error);
    EXPECT_THROW(psnr(Image(2, 2), Image(4, 1)), Error);
}

}  // namespace
}  // namespace raycast
