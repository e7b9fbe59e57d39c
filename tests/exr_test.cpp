// OpenEXR output and input (image/write_exr.cpp, image/read_exr.cpp) and `--aov all`: what is
// written reads back equal in half precision, through readImage and through OpenEXR itself,
// with the channel names and types compositors look for.
#include <gtest/gtest.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <Imath/half.h>
#include <fmt/core.h>

#include "core/error.h"
#include "image/read_image.h"
#include "image/write_image.h"
#include "render/render_aov_layers.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

class Exr : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(testing::TempDir()) / fmt::format("raycast-exr-{}-{}", getpid(),
                                                          testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

float roundedToHalf(float v) { return static_cast<float>(Imath::half(v)); }

// Every channel of an EXR file as floats (OpenEXR converts half and uint), with its type.
struct Channels {
    int width = 0, height = 0;
    std::map<std::string, Imf::PixelType> types;
    std::map<std::string, std::vector<float>> values;
};

Channels readChannels(const std::string& file) {
    Imf::InputFile in(file.c_str());
    const Imath::Box2i window = in.header().dataWindow();
    Channels c;
    c.width = window.max.x - window.min.x + 1;
    c.height = window.max.y - window.min.y + 1;
    Imf::FrameBuffer frame;
    for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
        c.types[it.name()] = it.channel().type;
        c.values[it.name()].resize(static_cast<std::size_t>(c.width) * c.height);
    }
    for (auto& [name, values] : c.values)
        frame.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data()), sizeof(float),
                                      sizeof(float) * static_cast<std::size_t>(c.width)));
    in.setFrameBuffer(frame);
    in.readPixels(window.min.y, window.max.y);
    return c;
}

TEST_F(Exr, ColourReadsBackEqualInHalfPrecision) {
    Image image(37, 23);  // odd sizes; values over many binades, above 1, and 0
    std::mt19937 random(7);
    std::uniform_real_distribution<float> exponent(-12, 6);
    for (float& v : image.rgb) v = std::exp2(exponent(random));
    image.rgb[0] = 0;
    writeImage(image, path("colour.exr"));
    const Image back = readImage(path("colour.exr"));
    ASSERT_EQ(back.width, 37);
    ASSERT_EQ(back.height, 23);
    for (std::size_t i = 0; i < image.rgb.size(); ++i) ASSERT_EQ(back.rgb[i], roundedToHalf(image.rgb[i])) << i;
    const Channels c = readChannels(path("colour.exr"));
    ASSERT_EQ(c.types.size(), 3u);
    for (const char* name : {"R", "G", "B"}) EXPECT_EQ(c.types.at(name), Imf::HALF) << name;
    EXPECT_EQ(c.values.at("G")[5 * 37 + 3], roundedToHalf(image.at(3, 5).y));
}

TEST_F(Exr, AovLayersHaveTheCompositorsChannelNamesAndValues) {
    AovLayers layers;
    layers.colour = Image(3, 2);
    layers.normal = Image(3, 2);
    for (std::size_t i = 0; i < layers.colour.rgb.size(); ++i) {
        layers.colour.rgb[i] = 0.1f * static_cast<float>(i);
        layers.normal.rgb[i] = i % 3 == 0 ? -0.6f : 0.8f;
    }
    layers.depth = {1.5f, 1e-3f, 123456.789f, INFINITY, 2, 3};
    layers.id = {1, 2, 100000, 0, 7, 7};
    writeImage(layers, path("aov.exr"));
    const Channels c = readChannels(path("aov.exr"));
    const std::map<std::string, Imf::PixelType> expected = {
        {"B", Imf::HALF},   {"G", Imf::HALF},   {"N.X", Imf::HALF}, {"N.Y", Imf::HALF},
        {"N.Z", Imf::HALF}, {"R", Imf::HALF},   {"Z", Imf::FLOAT},  {"id", Imf::UINT},
    };
    EXPECT_EQ(c.types, expected);
    for (std::size_t p = 0; p < 6; ++p) {
        EXPECT_EQ(c.values.at("R")[p], roundedToHalf(layers.colour.rgb[3 * p]));
        EXPECT_EQ(c.values.at("B")[p], roundedToHalf(layers.colour.rgb[3 * p + 2]));
        EXPECT_EQ(c.values.at("N.X")[p], roundedToHalf(layers.normal.rgb[3 * p]));
        EXPECT_EQ(c.values.at("N.Z")[p], roundedToHalf(layers.normal.rgb[3 * p + 2]));
        EXPECT_EQ(c.values.at("Z")[p], layers.depth[p]);  // float: exact, infinity included
        EXPECT_EQ(c.values.at("id")[p], static_cast<float>(layers.id[p]));
    }
    // readImage takes the colour layer.
    const Image colour = readImage(path("aov.exr"));
    EXPECT_EQ(colour.at(2, 1).x, roundedToHalf(layers.colour.pixel(2, 1)[0]));
    EXPECT_THROW(writeImage(layers, path("aov.pfm")), Error);
}

TEST_F(Exr, RenderedLayersAgreeWithEachOther) {
    // Two spheres, one behind the other's edge, and background.
    const Scene scene = loadSceneText(
        "Image { Width = 40; Height = 30; }\n"
        "Camera { Position = 0, 0, -10; LookAt = 0, 0, 0; FieldOfView = 30; }\n"
        "Light { Position = 0, 10, -10; }\n"
        "Sphere { Center = -0.8, 0, 0; Radius = 1; }\n"
        "Sphere { Center = 1, 0.3, 2; Radius = 1.2; }\n",
        "two.scene");
    const SceneAccel accel(scene);
    const AovLayers layers = renderAovLayers(accel);
    ASSERT_EQ(layers.id.size(), 40u * 30u);
    int seen[3] = {0, 0, 0};
    for (std::size_t i = 0; i < layers.id.size(); ++i) {
        ASSERT_LE(layers.id[i], 2u);
        ++seen[layers.id[i]];
        const float* n = &layers.normal.rgb[3 * i];
        if (layers.id[i] == 0) {
            EXPECT_TRUE(std::isinf(layers.depth[i]));
            EXPECT_EQ(n[0], 0);
            EXPECT_EQ(layers.colour.rgb[3 * i], 0);
        } else {
            EXPECT_GT(layers.depth[i], 7);  // the eye is 10 from the first centre, radius 1
            EXPECT_LT(layers.depth[i], 13);
            EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1, 1e-5);
            EXPECT_LT(n[2], 0.05);  // facing the eye, which looks along +z
        }
    }
    EXPECT_GT(seen[0], 0);
    EXPECT_GT(seen[1], 0);
    EXPECT_GT(seen[2], 0);
    EXPECT_TRUE(layers.colour.rgb == render(accel).rgb) << "the colour layer is the plain render";
}

TEST_F(Exr, MalformedFilesAreErrorsNamingThePath) {
    Image image(4, 4);
    writeImage(image, path("good.exr"));
    std::ifstream in(path("good.exr"), std::ios::binary);
    const std::string good(std::istreambuf_iterator<char>(in), {});
    for (std::size_t cut : {std::size_t{4}, std::size_t{20}, good.size() / 2, good.size() - 1}) {
        std::ofstream(path("cut.exr"), std::ios::binary) << good.substr(0, cut);
        try {
            readImage(path("cut.exr"));
            ADD_FAILURE() << cut << ": no error";
        } catch (const Error& e) {
            EXPECT_NE(e.message().find(path("cut.exr")), std::string::npos) << e.message();
        }
    }
}

struct CliResult {
    int status;
    std::string output;
};

CliResult runCli(const std::string& args) {
    FILE* pipe = popen((std::string(RAYCAST_CLI) + " " + args + " 2>&1").c_str(), "r");
    CliResult r{-1, {}};
    std::array<char, 4096> buffer;
    for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) r.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

TEST_F(Exr, CommandLineWritesColourAndAllLayers) {
    const std::string scene = std::string(RAYCAST_SOURCE_DIR) + "/scenes/gallery.scene";
    const std::string size = " -W 48 -H 32 -s 2 --quiet";
    ASSERT_EQ(runCli("render " + scene + " -o " + path("c.exr") + size).status, 0);
    ASSERT_EQ(runCli("render " + scene + " -o " + path("c.pfm") + size).status, 0);
    ASSERT_EQ(runCli("render " + scene + " -o " + path("all.exr") + " --aov all" + size).status, 0);
    const Image pfm = readImage(path("c.pfm")), exr = readImage(path("c.exr")), all = readImage(path("all.exr"));
    for (std::size_t i = 0; i < pfm.rgb.size(); ++i) {
        ASSERT_EQ(exr.rgb[i], roundedToHalf(pfm.rgb[i])) << i;
        ASSERT_EQ(all.rgb[i], exr.rgb[i]) << i;
    }
    EXPECT_EQ(readChannels(path("all.exr")).types.size(), 8u);
    const CliResult png = runCli("render " + scene + " -o " + path("all.png") + " --aov all" + size);
    EXPECT_EQ(png.status, 1);
    EXPECT_NE(png.output.find("--aov all writes one multi-layer OpenEXR file"), std::string::npos) << png.output;
    EXPECT_FALSE(fs::exists(path("all.png")));
}

}  // namespace
}  // namespace raycast
