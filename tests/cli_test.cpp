// The `raycast` command as a user runs it: exit codes, messages, and what it leaves on disk.
#include <gtest/gtest.h>

#include <fmt/core.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "image/psnr.h"
#include "image/read_image.h"
#include "run_command.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

using Result = CommandResult;

Result run(const std::string& args) { return runCommand(std::string(RAYCAST_CLI) + " " + args); }

class Cli : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(testing::TempDir()) / ("raycast-cli-" + std::to_string(getpid()) + "-" +
                                               testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }

    fs::path dir_;
};

const std::string example = std::string(RAYCAST_SOURCE_DIR) + "/scenes/notes-example.scene";

TEST_F(Cli, RendersTheExampleToEveryFormat) {
    for (const char* ext : {"png", "tga", "ppm", "pfm", "exr"}) {
        const std::string out = path(std::string("example.") + ext);
        const Result r = run(example + " -o " + out + " --width 64 --height 48");
        // The subcommand is required: the call above lacks it and must fail with usage help.
        EXPECT_NE(r.status, 0);
        const Result ok = run("render " + example + " -o " + out + " --width 64 --height 48 --quiet");
        ASSERT_EQ(ok.status, 0) << ok.output;
        EXPECT_TRUE(fs::exists(out)) << ext;
        EXPECT_GT(fs::file_size(out), 100u) << ext;
    }
    const Image png = readImage(path("example.png"));
    EXPECT_EQ(png.width, 64);
    EXPECT_EQ(png.height, 48);
}

TEST_F(Cli, SceneErrorNamesFileLineColumnAndTouchesNothing) {
    write("bad.scene", "Sphere {\n  Center = 0, 0, 0;\n  Radus = 1;\n}\n");
    write("out.png", "previous picture");
    const Result r = run("render " + path("bad.scene") + " -o " + path("out.png"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find(path("bad.scene") + ":3:3: error:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("did you mean 'Radius'?"), std::string::npos) << r.output;
    std::ifstream in(path("out.png"));
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "previous picture");
}

TEST_F(Cli, MissingSceneIsAnError) {
    const Result r = run("render " + path("nothing.scene") + " -o " + path("out.png"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("nothing.scene"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

TEST_F(Cli, RefusesToOverwriteTheSceneFile) {
    write("scene.png", "Sphere { Center = 0, 0, -5; Radius = 1; }\n");
    const Result r = run("render " + path("scene.png") + " -o " + path("scene.png"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("is the scene file"), std::string::npos) << r.output;
}

TEST_F(Cli, UnwritableDestinationIsReportedBeforeRendering) {
    const Result r = run("render " + example + " -o " + path("no/such/folder/out.png"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("no/such/folder"), std::string::npos) << r.output;
    const Result ext = run("render " + example + " -o " + path("out.gif"));
    EXPECT_EQ(ext.status, 1);
    EXPECT_NE(ext.output.find(".png"), std::string::npos) << ext.output;  // lists what is supported
}

TEST_F(Cli, StatsReportTimesRaysAndThroughput) {
    const Result r = run("render " + example + " -o " + path("s.png") + " --width 32 --height 24 --stats --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* word : {"scene", "build", "render", "rays", "Mrays/s"})
        EXPECT_NE(r.output.find(word), std::string::npos) << word << "\n" << r.output;
}

TEST_F(Cli, HelpTeachesTheSubcommandsAndOptions) {
    const Result top = run("--help");
    EXPECT_EQ(top.status, 0);
    EXPECT_NE(top.output.find("render"), std::string::npos);
    EXPECT_NE(top.output.find("Examples"), std::string::npos);
    const Result sub = run("render --help");
    EXPECT_EQ(sub.status, 0);
    for (const char* option : {"--width", "--height", "--spp", "--threads", "--encoding", "--aov", "--stats", "--quiet"})
        EXPECT_NE(sub.output.find(option), std::string::npos) << option;
    // The subcommand's own examples, not the top level's (which show `raycast view`).
    EXPECT_NE(sub.output.find("--aov normal"), std::string::npos) << sub.output;
    EXPECT_EQ(sub.output.find("raycast view"), std::string::npos) << sub.output;
}

// --max-memory bounds the scene's estimate and the picture's memory together; a refusal names
// both figures and writes nothing.
TEST_F(Cli, MaxMemoryRefusesWhatWouldNotFit) {
    const std::string out = path("a.png");
    std::string spheres;
    for (int i = 0; i < 1000; ++i) spheres += fmt::format("Sphere {{ Center = {}, 0, 0; Radius = 0.4; }}\n", i);
    write("spheres.scene", spheres);
    const Result tight = run("render " + path("spheres.scene") + " -o " + out + " --max-memory 64k -W 8 -H 8");
    EXPECT_EQ(tight.status, 1);
    EXPECT_NE(tight.output.find("error: the scene of "), std::string::npos) << tight.output;
    EXPECT_NE(tight.output.find("objects needs about "), std::string::npos) << tight.output;
    EXPECT_NE(tight.output.find(", more than the 64.0 KiB that --max-memory allows"), std::string::npos) << tight.output;
    EXPECT_FALSE(fs::exists(out));
    // An 8-bit picture is held whole in codes, 3 bytes a pixel.
    const Result picture = run("render " + example + " -o " + path("a.tga") + " --max-memory 1m -W 1000 -H 1000");
    EXPECT_EQ(picture.status, 1);
    EXPECT_NE(picture.output.find("error: the scene with a 1000 x 1000 picture needs about 2.9 MiB of memory, more than "
                                  "the 1.0 MiB that --max-memory allows"),
              std::string::npos)
        << picture.output;
    EXPECT_FALSE(fs::exists(path("a.tga")));
    const Result poster = run("render " + example + " -o " + path("a.tga") + " --max-memory 1g -W 32768 -H 32768");
    EXPECT_NE(poster.output.find("error: the scene with a 32768 x 32768 picture needs about 3.0 GiB of memory, more than "
                                 "the 1.0 GiB that --max-memory allows"),
              std::string::npos)
        << poster.output;
    const Result floats = run("render " + example + " -o " + path("a.pfm") + " --max-memory 8m -W 1000 -H 1000");
    EXPECT_NE(floats.output.find("error: the scene with a 1000 x 1000 picture as floats needs about 11.4 MiB"),
              std::string::npos)
        << floats.output;
    EXPECT_EQ(run("render " + example + " -o " + out + " --max-memory 16m -W 1000 -H 1000 -q").status, 0);
    EXPECT_TRUE(fs::exists(out));
}

// A PNG larger than a band of the memory left is a poster: rendered and written band by band,
// with the bytes of the picture rendered in one piece. 2000 x 64 is 375 KiB of codes, one piece
// unbounded; within 1700 KiB a band is one row of tiles (16 rows) besides the 1 MiB of a file band.
TEST_F(Cli, APosterInBandsIsThePictureInOnePiece) {
    const std::string size = " -W 2000 -H 64 --spp 2 -q --stats";
    const Result whole = run("render " + example + " -o " + path("whole.png") + size);
    ASSERT_EQ(whole.status, 0) << whole.output;
    EXPECT_EQ(whole.output.find("bands "), std::string::npos) << whole.output;
    const Result banded = run("render " + example + " -o " + path("banded.png") + size + " --max-memory 1700k");
    ASSERT_EQ(banded.status, 0) << banded.output;
    EXPECT_NE(banded.output.find("bands              4  of 16 rows"), std::string::npos) << banded.output;
    const auto bytes = [&](const std::string& name) {
        std::ifstream in(path(name), std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_GT(bytes("whole.png").size(), 1000u);
    EXPECT_TRUE(bytes("whole.png") == bytes("banded.png"));
    // An EXR poster, of the colour and of every AOV layer: within 3300 KiB (12 bytes a pixel as
    // rendered, 6 on the way, OpenEXR's 128 rows and 1 MiB) and 9 MiB (56, 20) bands of 16 rows.
    for (const auto& [name, extra] : {std::pair<std::string, std::string>{"c", " --max-memory 3300k"},
                                      std::pair<std::string, std::string>{"all", " --aov all --max-memory 9m"}}) {
        const std::string aov = name == "all" ? " --aov all" : "";
        const Result one = run("render " + example + " -o " + path(name + "-whole.exr") + size + aov);
        ASSERT_EQ(one.status, 0) << one.output;
        EXPECT_EQ(one.output.find("bands "), std::string::npos) << one.output;
        const Result bands = run("render " + example + " -o " + path(name + "-banded.exr") + size + extra);
        ASSERT_EQ(bands.status, 0) << bands.output;
        EXPECT_NE(bands.output.find("bands              4  of 16 rows"), std::string::npos) << name << bands.output;
        EXPECT_GT(bytes(name + "-whole.exr").size(), 1000u);
        EXPECT_TRUE(bytes(name + "-whole.exr") == bytes(name + "-banded.exr")) << name;
    }
}

TEST_F(Cli, BadOptionValuesAreRejected) {
    EXPECT_NE(run("render " + example + " --width 0 -o " + path("a.png")).status, 0);
    EXPECT_NE(run("render " + example + " --encoding gamma -o " + path("a.png")).status, 0);
    EXPECT_FALSE(fs::exists(path("a.png")));
}

// One rule for every subcommand (main.cpp): 2 for a command line that cannot be parsed, 1 for
// an error found while running, 0 for help and version.
TEST_F(Cli, ExitStatusIsTwoForUsageErrorsAndOneForTheRest) {
    const std::string out = " -o " + path("a.png");
    const char* usage[] = {
        "",                                                // no subcommand
        "draw x.scene",                                    // unknown subcommand
        "render",                                          // missing scene
        "render SCENE --width 0",                          // a value out of range (CLI11: 105)
        "render SCENE --width wide",                       // not a number
        "render SCENE -o a.png -o b.png",                  // an option given twice (CLI11: 114)
        "render SCENE --colour red",                       // an unknown option
        "render SCENE --aov shiny",                        // not one of the choices
        "render SCENE --quality 101",                      // JPEG quality out of range
        "render SCENE --max-memory 2X",                    // not a size
        "render SCENE --max-memory 0",
        "render SCENE --threads -1",
        "view SCENE --width 1",                            // the viewer's own range
        "view",
    };
    auto withScene = [&](std::string args) {
        if (const std::size_t at = args.find("SCENE"); at != std::string::npos) args.replace(at, 5, example);
        return args;
    };
    for (const char* args : usage) {
        const Result r = run(withScene(args) + (std::string(args).find("-o") == std::string::npos ? out : ""));
        EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find("--help"), std::string::npos) << args << "\n" << r.output;
    }
    EXPECT_FALSE(fs::exists(path("a.png")));

    write("bad.scene", "Sphere { Radius = 1; }\n");
    const char* failures[] = {
        "render BAD",                    // a scene error
        "render MISSING",                // a missing scene file
        "render SCENE -o /nonexistent/a.png",  // an unwritable destination
        "render SCENE -o a.gif",         // an unknown output format
        "view MISSING",
    };
    for (const char* args : failures) {
        std::string a = withScene(args);
        if (const std::size_t at = a.find("BAD"); at != std::string::npos) a.replace(at, 3, path("bad.scene"));
        if (const std::size_t at = a.find("MISSING"); at != std::string::npos) a.replace(at, 7, path("none.scene"));
        const Result r = run(a);
        EXPECT_EQ(r.status, 1) << args << "\n" << r.output;
        EXPECT_NE(r.output.find("error"), std::string::npos) << args << "\n" << r.output;
    }
    for (const char* args : {"--help", "render --help", "view --help", "--version"}) EXPECT_EQ(run(args).status, 0) << args;
}

TEST_F(Cli, MoreThreadsThanCoresAreClampedWithOneNoteInRaycastsWords) {
    const Result r = run("render " + example + " -o " + path("t.png") + " --width 32 --height 24 --threads 1000 --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.find("TBB"), std::string::npos) << r.output;  // oneTBB's own warning
    const std::string note = "raycast: --threads 1000: this process may use ";
    ASSERT_NE(r.output.find(note), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find(note, r.output.find(note) + 1), std::string::npos) << "said once\n" << r.output;
    const Result quiet = run("render " + example + " -o " + path("u.png") + " --width 32 --height 24 --threads 1 --quiet");
    EXPECT_EQ(quiet.output, "");
}

TEST_F(Cli, JpegOutputIsTheSameSceneAndHonoursQuality) {
    const std::string size = " --width 96 --height 72 --quiet";
    ASSERT_EQ(run("render " + example + " -o " + path("a.png") + size).status, 0);
    ASSERT_EQ(run("render " + example + " -o " + path("a.jpg") + size).status, 0);
    ASSERT_EQ(run("render " + example + " -o " + path("b.jpeg") + size + " --quality 30").status, 0);
    const Image png = readImage(path("a.png")), jpg = readImage(path("a.jpg")), low = readImage(path("b.jpeg"));
    EXPECT_GT(psnr(png, jpg), 30.0);  // the same sRGB-encoded picture, up to JPEG's loss
    EXPECT_GT(psnr(png, jpg), psnr(png, low));
    EXPECT_LT(fs::file_size(path("b.jpeg")), fs::file_size(path("a.jpg")));
}

TEST_F(Cli, DeviceIsCheckedAndTheDefaultIsTheCpu) {
    const Result bad = run("render " + example + " -o " + path("d.png") + " --device tpu");
    EXPECT_EQ(bad.status, 2) << bad.output;
    const Result cpu = run("render " + example + " -o " + path("c.png") + " --width 32 --height 24 --stats --quiet");
    EXPECT_NE(cpu.output.find("device  CPU"), std::string::npos) << cpu.output;
}

#ifdef RAYCAST_HAVE_GPU
// --device gpu on whatever GL device the machine has (llvmpipe in CI): the same picture, and
// --stats names the renderer and reports GPU time.
TEST_F(Cli, GpuRendersTheSamePictureAndReportsItsDevice) {
    const std::string size = " --width 96 --height 54 --quiet";
    ASSERT_EQ(run("render " + example + " -o " + path("cpu.png") + size).status, 0);
    const Result gpu = run("render " + example + " -o " + path("gpu.png") + size + " --device gpu --stats");
    ASSERT_EQ(gpu.status, 0) << gpu.output;
    for (const char* line : {"device  GPU: ", "GPU time (timer queries)", "EGL"})
        EXPECT_NE(gpu.output.find(line), std::string::npos) << line << "\n" << gpu.output;
    EXPECT_GE(psnr(readImage(path("cpu.png")), readImage(path("gpu.png"))), 40.0);
    ASSERT_EQ(run("render " + example + " -o " + path("cpu.pfm") + size).status, 0);
    ASSERT_EQ(run("render " + example + " -o " + path("gpu.pfm") + size + " --device gpu").status, 0);
    EXPECT_GE(psnr(readImage(path("cpu.pfm")), readImage(path("gpu.pfm"))), 40.0);
    // --aov all: the four layers from the GPU's passes, in one EXR whose colour is the CPU's too.
    ASSERT_EQ(run("render " + example + " -o " + path("gpu.exr") + size + " --device gpu --aov all").status, 0);
    EXPECT_GE(psnr(readImage(path("cpu.pfm")), readImage(path("gpu.exr"))), 40.0);
}

TEST_F(Cli, NoGlDeviceIsOneLineAndExitOneAndAutoFallsBackToTheCpu) {
    // No EGL vendor library at all: what a machine without any GL driver sees.
    setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json", 1);
    const Result gpu = run("render " + example + " -o " + path("g.png") + " --width 32 --height 24 --device gpu");
    const Result automatic = run("render " + example + " -o " + path("a.png") + " --width 32 --height 24 --device auto --stats");
    unsetenv("__EGL_VENDOR_LIBRARY_FILENAMES");
    EXPECT_EQ(gpu.status, 1) << gpu.output;
    EXPECT_EQ(gpu.output.rfind("error: no usable OpenGL 4.5 device", 0), 0u) << gpu.output;
    EXPECT_EQ(std::count(gpu.output.begin(), gpu.output.end(), '\n'), 1) << gpu.output;
    EXPECT_FALSE(fs::exists(path("g.png")));
    EXPECT_EQ(automatic.status, 0) << automatic.output;
    EXPECT_NE(automatic.output.find("device  CPU"), std::string::npos) << automatic.output;
}
#endif

}  // namespace
}  // namespace raycast
