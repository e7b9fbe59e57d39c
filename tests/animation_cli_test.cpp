// `raycast render` of an animation: one picture per frame through the output pattern, --frames,
// --resume after an interruption, and each frame the picture of its camera.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/core.h>

#include "run_command.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

CommandResult run(const std::string& args) { return runCommand(std::string(RAYCAST_CLI) + " " + args); }

// The notes' example seen from a camera that moves from z = -60 at frame 0 to z = -100 at
// frame 4 and turns a quarter about the spheres over the 5 frames.
std::string turntable(int frames = 5) {
    return "Image { Width = 48; Height = 32; Samples = 2; }\n"
           "Camera { Position = 0, 0, -60; LookAt = 0, 0, 0; }\n"
           "Animation { Frames = " + std::to_string(frames) + "; Orbit = 90; }\n"
           "Keyframe { Frame = 0; Camera.Position = 0, 0, -60; }\n"
           "Keyframe { Frame = 4; Camera.Position = 0, 0, -100; }\n"
           "Light { Position = 0, 240, -100; }\n"
           "Material { Id = 0; Diffuse = 1, 1, 0; Reflection = 0.5; }\n"
           "Sphere { Center = 20, 20, 0; Radius = 9; Material.Id = 0; }\n"
           "Sphere { Center = -20, 0, 0; Radius = 12; }\n";
}

class AnimationCli : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(testing::TempDir()) / ("raycast-animation-" + std::to_string(getpid()) + "-" +
                                               testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "frames");
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
    std::vector<std::string> frames() const {
        std::vector<std::string> names;
        for (const fs::directory_entry& e : fs::directory_iterator(dir_ / "frames"))
            names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
    fs::path dir_;
};

TEST_F(AnimationCli, WritesOneFramePerNumberAndNeedsAPattern) {
    write("t.scene", turntable());
    const CommandResult single = run("render " + path("t.scene") + " -o " + path("out.png"));
    EXPECT_EQ(single.status, 1);
    EXPECT_NE(single.output.find("the scene has 5 frames: give -o a pattern with one integer for the frame number"),
              std::string::npos)
        << single.output;
    EXPECT_FALSE(fs::exists(path("out.png")));

    const CommandResult r = run("render " + path("t.scene") + " -o " + path("frames/shot-%04d.png") + " --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(frames(), (std::vector<std::string>{"shot-0000.png", "shot-0001.png", "shot-0002.png", "shot-0003.png",
                                                  "shot-0004.png"}));
    EXPECT_NE(readAll(path("frames/shot-0000.png")), readAll(path("frames/shot-0001.png")));
}

// Frame 2 (half way between the keyframes, at z = -80, turned by 90 * 2 / 5 = 36 degrees) has the
// bytes of a single picture rendered from that camera; the orbit is left out here so that the
// camera is exact: z = -80.
TEST_F(AnimationCli, AFrameIsThePictureOfItsCamera) {
    std::string scene = turntable();
    scene.replace(scene.find(" Orbit = 90;"), 12, "");
    write("t.scene", scene);
    ASSERT_EQ(run("render " + path("t.scene") + " -o " + path("frames/%d.png") + " --frames 2:3 -q").status, 0);
    EXPECT_EQ(frames(), std::vector<std::string>{"2.png"});
    std::string still = turntable();
    still = still.substr(0, still.find("Animation")) + still.substr(still.find("Light"));
    still.replace(still.find("0, 0, -60"), 9, "0, 0, -80");
    write("still.scene", still);
    ASSERT_EQ(run("render " + path("still.scene") + " -o " + path("still.png") + " -q").status, 0);
    EXPECT_EQ(readAll(path("frames/2.png")), readAll(path("still.png")));
}

TEST_F(AnimationCli, FramesOutsideTheAnimationAreAnError) {
    write("t.scene", turntable());
    const CommandResult r = run("render " + path("t.scene") + " -o " + path("frames/%d.png") + " --frames 3:6");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("--frames 3:6: the scene has frames 0 to 4; give A:B with 0 <= A < B <= 5"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(run("render " + path("t.scene") + " -o " + path("frames/%d.png") + " --frames 3").status, 2);
    EXPECT_TRUE(frames().empty());
}

// --resume renders only the frames missing on disk and leaves the others as they are.
TEST_F(AnimationCli, ResumeRendersOnlyMissingFrames) {
    write("t.scene", turntable());
    const std::string render = "render " + path("t.scene") + " -o " + path("frames/f%02d.png") + " -q";
    ASSERT_EQ(run(render).status, 0);
    const std::string frame3 = readAll(path("frames/f03.png"));
    fs::remove(path("frames/f03.png"));
    write("frames/f01.png", "kept");  // not a picture: --resume does not look inside
    const CommandResult r = run(render + " --resume --stats");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("frames             1  rendered and written of 5 asked for (4 on disk already)"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(readAll(path("frames/f03.png")), frame3);
    EXPECT_EQ(readAll(path("frames/f01.png")), "kept");
}

// Interrupted between frames: the frames written are complete, the one being rendered is not
// written, no temporary file is left, and --resume completes the animation with the same bytes.
TEST_F(AnimationCli, InterruptedThenResumedGivesTheSameFrames) {
    std::string scene = turntable(40);
    scene.replace(scene.find("Width = 48; Height = 32; Samples = 2;"), 37, "Width = 320; Height = 240; Samples = 16;");
    write("t.scene", scene);
    const std::string pattern = path("frames/%03d.png");
    const std::string log = path("log.txt");
    const pid_t pid = spawnLogged({RAYCAST_CLI, "render", path("t.scene"), "-o", pattern, "-q", "-t", "1"}, log);
    ASSERT_NE(pid, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (frames().size() < 2 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(kill(pid, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT) << readAll(log);
    const std::size_t done = frames().size();
    EXPECT_GE(done, 2u);
    ASSERT_LT(done, 40u) << "the render ended before the signal";
    EXPECT_NE(readAll(log).find("raycast: interrupted after " + std::to_string(done) +
                                " of 40 frames; --resume renders the rest"),
              std::string::npos)
        << readAll(log);
    for (const std::string& name : frames()) EXPECT_EQ(name.size(), 7u) << name;  // no temporary file

    // Resumed up to two frames past the interruption (not all 40, to keep the test short), the
    // frames have the bytes of a fresh render of the same range.
    const std::string until = std::to_string(std::min<std::size_t>(done + 2, 40));
    const CommandResult resumed = run("render " + path("t.scene") + " -o " + pattern + " -q --resume --frames 0:" + until);
    ASSERT_EQ(resumed.status, 0) << resumed.output;
    ASSERT_EQ(run("render " + path("t.scene") + " -o " + path("fresh-%03d.png") + " -q --frames 0:" + until).status, 0);
    for (std::size_t k = 0; k < std::stoul(until); ++k) {
        const std::string name = fmt::format("{:03d}.png", k);
        EXPECT_EQ(readAll(path("frames/" + name)), readAll(path("fresh-" + name))) << name;
    }
}

}  // namespace
}  // namespace raycast
