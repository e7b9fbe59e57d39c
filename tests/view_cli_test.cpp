// `raycast view` as a test drives it: in a real SDL window on a virtual X display. ctest runs
// these under xvfb-run (test ViewerUnderXvfb, tests/CMakeLists.txt); without a display they
// skip. Every run of the viewer is bounded by `timeout`, and every wait inside it by its replay
// step's timeout, so a broken viewer fails these tests instead of hanging them.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>

#include <fmt/core.h>

#include "image/psnr.h"
#include "image/read_image.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

bool haveDisplay() {
    const char* display = std::getenv("DISPLAY");
    return display && *display;
}

#define REQUIRE_DISPLAY() \
    if (!haveDisplay()) GTEST_SKIP() << "no X display; ctest runs these under xvfb-run (ViewerUnderXvfb)"

// The command running, its stdout and stderr read line by line as it goes.
class Process {
public:
    explicit Process(const std::string& args) {
        const std::string command = "timeout 60 " + std::string(RAYCAST_CLI) + " " + args + " 2>&1";
        pipe_ = popen(command.c_str(), "r");
    }
    ~Process() {
        if (pipe_) finish();
    }

    // Reads lines until one contains `text`; false when the output ended first.
    bool waitFor(const std::string& text) {
        char line[4096];
        while (std::fgets(line, sizeof line, pipe_)) {
            output_ += line;
            if (std::string(line).find(text) != std::string::npos) return true;
        }
        return false;
    }
    int finish() {
        waitFor("\x01");  // to the end
        const int status = pclose(pipe_);
        pipe_ = nullptr;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    const std::string& output() const { return output_; }

private:
    FILE* pipe_ = nullptr;
    std::string output_;
};

class ViewCli : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(testing::TempDir()) / ("raycast-view-" + std::to_string(getpid()) + "-" +
                                               testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir_);  // a failure leaves the screenshots to look at
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    // As editors save: a new file renamed over the old one, so the viewer never reads half of it.
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name) + ".tmp") << text;
        fs::rename(path(name) + ".tmp", path(name));
    }
    int run(const std::string& args, std::string* output = nullptr) const {
        Process p(args);
        const int status = p.finish();
        if (output) *output = p.output();
        return status;
    }
    double psnrOf(const std::string& a, const std::string& b) const { return psnr(readImage(path(a)), readImage(path(b))); }

    fs::path dir_;
};

const std::string example = std::string(RAYCAST_SOURCE_DIR) + "/scenes/notes-example.scene";

// The viewer's behaviour on each device it renders on: the CPU, and the GPU (llvmpipe under Xvfb
// in CI) where the GPU renderer is built.
class ViewCliOn : public ViewCli, public testing::WithParamInterface<const char*> {
protected:
    std::string view(const std::string& args) const { return "view " + args + " --device " + GetParam(); }
};

#ifdef RAYCAST_HAVE_GPU
INSTANTIATE_TEST_SUITE_P(Devices, ViewCliOn, testing::Values("cpu", "gpu"), [](const auto& info) { return std::string(info.param); });
#else
INSTANTIATE_TEST_SUITE_P(Devices, ViewCliOn, testing::Values("cpu"), [](const auto& info) { return std::string(info.param); });
#endif

// A camera orbited by the viewer's drag rates (half a degree per pixel; dragging right turns the
// scene right, dragging down raises the eye) and dollied by 0.9 a wheel notch, written out in
// spherical coordinates about LookAt, with y up: offset = r (cos e sin a, sin e, cos e cos a).
struct Orbit {
    double lookAt[3];
    double r, azimuth, elevation;  // radians

    Orbit(const double (&position)[3], const double (&target)[3]) {
        for (int i = 0; i < 3; ++i) lookAt[i] = target[i];
        const double x = position[0] - target[0], y = position[1] - target[1], z = position[2] - target[2];
        r = std::sqrt(x * x + y * y + z * z);
        azimuth = std::atan2(x, z);
        elevation = std::asin(y / r);
    }
    void drag(double dx, double dy) {
        azimuth -= dx * std::numbers::pi / 360;
        elevation += dy * std::numbers::pi / 360;
    }
    void wheel(double notches) { r *= std::pow(0.9, notches); }
    std::string cameraBlock(double fov) const {
        const double x = r * std::cos(elevation) * std::sin(azimuth), y = r * std::sin(elevation),
                     z = r * std::cos(elevation) * std::cos(azimuth);
        return fmt::format("Camera {{ Position = {:.17g}, {:.17g}, {:.17g}; LookAt = {}, {}, {}; FieldOfView = {}; }}\n",
                           lookAt[0] + x, lookAt[1] + y, lookAt[2] + z, lookAt[0], lookAt[1], lookAt[2], fov);
    }
};

TEST_F(ViewCli, HelpListsTheControls) {
    std::string out;
    ASSERT_EQ(run("view --help", &out), 0) << out;
    for (const char* what : {"left drag", "orbit", "right/middle drag", "pan", "wheel", "W A S D ", "Q E ", "P or F12",
                             "Esc", "--frames", "--screenshot", "--replay"})
        EXPECT_NE(out.find(what), std::string::npos) << what;
}

TEST_F(ViewCli, AMissingSceneIsAnErrorBeforeAnyWindow) {
    std::string out;
    EXPECT_EQ(run("view " + path("nothing.scene"), &out), 1);
    EXPECT_NE(out.find(path("nothing.scene") + ": error: cannot open scene file"), std::string::npos) << out;
}

TEST_P(ViewCliOn, TheRefinedStillMatchesTheRenderOfTheSameSceneAndCamera) {
    REQUIRE_DISPLAY();
    std::string out;
    ASSERT_EQ(run(view(example + " --width 160 --height 90 --spp 4 --frames 1000 --screenshot " + path("view.png")), &out), 0)
        << out;
    EXPECT_NE(out.find("screenshot " + path("view.png") + " 160x90 4 spp"), std::string::npos) << out;
    ASSERT_EQ(run("render " + example + " --width 160 --height 90 --spp 4 --quiet -o " + path("render.png"), &out), 0);
    EXPECT_GE(psnrOf("view.png", "render.png"), 40);
}

const char* objects = R"(Image { Background = 0.1, 0.1, 0.2; }
Light { Position = 10, 20, -10; }
Material { Id = 1; Diffuse = 1, 0.2, 0.2; }
Material { Id = 2; Diffuse = 0.2, 1, 0.2; Specular = 0.5, 0.5, 0.5; }
Material { Id = 3; Diffuse = 0.3, 0.3, 1; Reflection = 0.3; }
Plane { Normal = 0, 1, 0; Distance = 0; }
Sphere { Center = 0, 1, 0; Radius = 1; Material.Id = 1; }
Sphere { Center = 2.5, 0.7, 1; Radius = 0.7; Material.Id = 2; }
Cylinder { Start = -2.5, 0, 1; End = -2.5, 2, 1; Radius = 0.5; Material.Id = 3; }
)";

TEST_P(ViewCliOn, ScriptedOrbitAndDollyMatchTheRenderFromTheCameraTheFormulaGives) {
    REQUIRE_DISPLAY();
    const double position[3] = {0, 2, -8}, target[3] = {0, 1, 0};
    Orbit orbit(position, target);
    write("scene.scene", orbit.cameraBlock(40) + objects);
    write("orbit.replay", "drag left 60 0 6\ndrag left 0 40 4\nwheel 3\nstill\nscreenshot " + path("view.png") + "\nquit\n");
    std::string out;
    ASSERT_EQ(run(view(path("scene.scene") + " --width 160 --height 90 --spp 4 --replay " + path("orbit.replay")), &out), 0)
        << out;

    orbit.drag(60, 0);
    orbit.drag(0, 40);
    orbit.wheel(3);
    write("orbited.scene", orbit.cameraBlock(40) + objects);
    ASSERT_EQ(run("render " + path("orbited.scene") + " --width 160 --height 90 --spp 4 --quiet -o " + path("render.png"),
                  &out), 0) << out;
    EXPECT_GE(psnrOf("view.png", "render.png"), 40);
    // And the scene did turn: the unmoved camera's picture is another one.
    ASSERT_EQ(run("render " + path("scene.scene") + " --width 160 --height 90 --spp 4 --quiet -o " + path("start.png"), &out), 0);
    EXPECT_LT(psnrOf("view.png", "start.png"), 25);
}

// Space plays the animation and pauses it; the still then is the render of the frame it paused
// at, and the replay's fixed 30 frames a second make that frame the same every run.
TEST_F(ViewCli, SpacePlaysTheAnimationAndPausesAtAFrame) {
    REQUIRE_DISPLAY();
    write("scene.scene", "Camera { Position = 0, 2, -8; LookAt = 0, 1, 0; FieldOfView = 40; }\n"
                         "Animation { Frames = 48; Orbit = 360; }\n" + std::string(objects));
    write("play.replay", "key space\nframes 20\nkey space\nstill\nscreenshot " + path("view.png") + "\nquit\n");
    std::string out;
    ASSERT_EQ(run("view " + path("scene.scene") + " --width 160 --height 90 --spp 4 --replay " + path("play.replay"),
                  &out), 0) << out;
    EXPECT_NE(out.find("play from frame 0"), std::string::npos) << out;
    std::smatch paused;
    ASSERT_TRUE(std::regex_search(out, paused, std::regex("pause at frame ([0-9]+)"))) << out;
    const int frame = std::stoi(paused[1]);
    EXPECT_GT(frame, 5) << out;  // 20 frames at 30 a second are 16 frames of the animation at 24
    EXPECT_LT(frame, 30) << out;
    ASSERT_EQ(run("render " + path("scene.scene") + " --width 160 --height 90 --spp 4 --quiet -o " + path("frame%d.png") +
                      fmt::format(" --frames {}:{}", frame, frame + 1),
                  &out), 0) << out;
    EXPECT_GE(psnrOf("view.png", fmt::format("frame{}.png", frame)), 40);
}

// A molecular trajectory plays model by model: paused at frame k, the viewer shows model k + 1,
// as `raycast render --frames k:k+1` renders it, where it used to show the first model in every
// frame. The camera stays (no orbit), so only the model tells the frames apart.
TEST_P(ViewCliOn, ATrajectoryPlaysFrameByFrameEachFramesModel) {
    REQUIRE_DISPLAY();
    std::string xyz;  // 8 models: an oxygen passing in front of a carbon at rest, left to right
    for (int k = 0; k < 8; ++k) xyz += fmt::format("2\nmodel {}\nC 0 0 0\nO {:.3f} 0 -1\n", k + 1, -3 + 6.0 * k / 7);
    write("path.xyz", xyz);
    write("scene.scene", "Image { Background = 0.1, 0.1, 0.2; }\n"
                         "Camera { Position = 0, 0, -10; LookAt = 0, 0, 0; FieldOfView = 40; }\n"
                         "Light { Position = 10, 20, -10; }\n"
                         "Blob { File = \"path.xyz\"; Threshold = 0.2; Colour = ByElement; }\n");
    // A few frames only: on the GPU each model is laid out, uploaded and compiled again.
    write("play.replay", "key space\nframes 3\nkey space\nstill\nscreenshot " + path("view.png") + "\nquit\n");
    std::string out;
    ASSERT_EQ(run(view(path("scene.scene") + " --width 160 --height 90 --spp 4 --replay " + path("play.replay")), &out), 0)
        << out;
    std::smatch paused;
    ASSERT_TRUE(std::regex_search(out, paused, std::regex("pause at frame ([0-9]+)"))) << out;
    const int frame = std::stoi(paused[1]);
    ASSERT_GT(frame, 1) << out;  // 4 frames at 30 a second are 3 frames of the animation at 24
    ASSERT_LT(frame, 8) << out;
    const std::string render = "render " + path("scene.scene") + " --width 160 --height 90 --spp 4 --quiet -o " +
                               path("frame%d.png");
    ASSERT_EQ(run(render + fmt::format(" --frames {}:{}", frame, frame + 1), &out), 0) << out;
    ASSERT_EQ(run(render + " --frames 0:1", &out), 0) << out;
    const std::string shown = fmt::format("frame{}.png", frame);
    EXPECT_GE(psnrOf("view.png", shown), 40);
    EXPECT_LT(psnrOf("frame0.png", shown), 25);  // the frames differ: the oxygen has moved
    EXPECT_LT(psnrOf("view.png", "frame0.png"), 25);
}

std::string sphereScene(const char* diffuse) {
    return fmt::format(R"(Image {{ Background = 0.05, 0.07, 0.15; }}
Camera {{ Position = 20, 20, -60; LookAt = 20, 20, 0; FieldOfView = 30; }}
Light {{ Position = 0.0, 240.0, -100.0; }}
Material {{ Id = 0; Diffuse = {}; }}
Sphere {{ Center = 20.0, 20.0, 0.0; Radius = 9.0; Material.Id = 0; }}
)", diffuse);
}

Colour upperMiddle(const Image& image) { return image.at(image.width / 2, image.height * 3 / 8); }

TEST_P(ViewCliOn, HotReloadFollowsEditsKeepsTheCameraAndShowsErrorsWithoutDying) {
    REQUIRE_DISPLAY();
    write("live.scene", sphereScene("1, 1, 0"));
    write("live.replay", "drag left 40 0 4\nstill\nscreenshot " + path("a.png") +
                             "\nreload 1\nstill\nscreenshot " + path("b.png") +
                             "\nreload 2\ncapture " + path("error-window.png") + "\nscreenshot " + path("c.png") +
                             "\nreload 3\nstill\nscreenshot " + path("d.png") + "\nquit\n");
    Process viewer(view(path("live.scene") + " --width 160 --height 90 --spp 4 --replay " + path("live.replay")));

    ASSERT_TRUE(viewer.waitFor("screenshot " + path("a.png"))) << viewer.output();
    write("live.scene", sphereScene("0, 1, 1"));  // yellow to cyan
    ASSERT_TRUE(viewer.waitFor("screenshot " + path("b.png"))) << viewer.output();
    write("live.scene", sphereScene("0, 1, 1") + "Sphere { Center = 1, 2, 3; Radius = ; }\n");
    ASSERT_TRUE(viewer.waitFor("screenshot " + path("c.png"))) << viewer.output();
    write("live.scene", sphereScene("1, 0, 1"));  // fixed, and magenta
    ASSERT_TRUE(viewer.waitFor("screenshot " + path("d.png"))) << viewer.output();
    EXPECT_EQ(viewer.finish(), 0) << viewer.output();

    // The error names file:line:column on the terminal.
    EXPECT_TRUE(std::regex_search(viewer.output(), std::regex(path("live.scene") + ":6:[0-9]+: error: ")))
        << viewer.output();

    const Image a = readImage(path("a.png")), b = readImage(path("b.png")), c = readImage(path("c.png")),
                d = readImage(path("d.png"));
    EXPECT_GT(upperMiddle(a).x, 0.5);
    EXPECT_LT(upperMiddle(a).z, 0.3);
    EXPECT_LT(upperMiddle(b).x, 0.3);
    EXPECT_GT(upperMiddle(b).z, 0.5);
    EXPECT_TRUE(c.rgb == b.rgb) << "the last good picture stays while the scene has an error";
    EXPECT_GT(upperMiddle(d).x, 0.5);
    EXPECT_LT(upperMiddle(d).y, 0.3);

    // The reload kept the user's orbit: b is the cyan scene seen from the dragged camera.
    const double position[3] = {20, 20, -60}, target[3] = {20, 20, 0};
    Orbit orbit(position, target);
    orbit.drag(40, 0);
    const std::string cyan = sphereScene("0, 1, 1");
    write("cyan.scene", cyan.substr(0, cyan.find("Camera")) + orbit.cameraBlock(30) + cyan.substr(cyan.find("Light")));
    std::string out;
    ASSERT_EQ(run("render " + path("cyan.scene") + " --width 160 --height 90 --spp 4 --quiet -o " + path("cyan.png"), &out), 0)
        << out;
    EXPECT_GE(psnrOf("b.png", "cyan.png"), 40);

    // The window showed the message over the picture: error-red text in its lower part.
    const Image shown = readImage(path("error-window.png"));
    int red = 0;
    for (int y = shown.height / 2; y < shown.height; ++y)
        for (int x = 0; x < shown.width; ++x) {
            const Colour p = shown.at(x, y);
            red += p.x > 0.9 && p.y > 0.3 && p.y < 0.55 && p.z < 0.5;
        }
    EXPECT_GT(red, 50);
}

TEST_F(ViewCli, AReplayWaitThatIsNeverReachedTimesOutInsteadOfHanging) {
    REQUIRE_DISPLAY();
    write("wait.replay", "reload 1 0.5\nquit\n");
    std::string out;
    EXPECT_EQ(run("view " + example + " --width 64 --height 36 --replay " + path("wait.replay"), &out), 2);
    EXPECT_NE(out.find(path("wait.replay") + ":1: error: replay step timed out"), std::string::npos) << out;
}

}  // namespace
}  // namespace raycast
