// SIGINT and SIGTERM during a render: the command stops, says so, exits 128 + the signal's
// number, and the destination keeps its previous contents, with no temporary file left beside it.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_command.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

// True once the process has a handler for both signals (SigCgt in /proc/PID/status), so the
// signal is not sent before the command could catch it.
bool catchesSignals(pid_t pid) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("SigCgt:", 0) != 0) continue;
        const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
        const auto bit = [](int signal) { return 1ULL << (signal - 1); };
        return (mask & bit(SIGINT)) && (mask & bit(SIGTERM));
    }
    return false;
}

class Interrupt : public testing::TestWithParam<int> {
protected:
    void SetUp() override {
        dir_ = fs::path(testing::TempDir()) / ("raycast-interrupt-" + std::to_string(getpid()) + "-" +
                                               std::to_string(GetParam()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

// Renders gallery.scene to `name` (with `extra` options) and sends the signal well into the render.
void interruptRender(int signal, const fs::path& dir, const std::vector<std::string>& extra,
                     const std::string& name = "out.png") {
    const fs::path out = dir / name, log = dir / "log.txt";
    { std::ofstream(out) << "previous picture"; }
    // Far more work than the test waits for: 1024 x 1024 pixels at 1024 samples each.
    const std::string scene = std::string(RAYCAST_SOURCE_DIR) + "/scenes/gallery.scene";
    std::vector<std::string> args{RAYCAST_CLI, "render", scene, "-o", out.string(), "--width", "1024", "--height", "1024",
                                  "--spp", "1024", "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const pid_t pid = spawnLogged(args, log);
    ASSERT_NE(pid, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!catchesSignals(pid) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // well into the render
    ASSERT_EQ(kill(pid, signal), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);

    const std::string output = readAll(log);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << "\n" << output;
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal) << output;
    EXPECT_NE(output.find("raycast: interrupted, '" + out.string() + "' left unchanged"), std::string::npos) << output;
    EXPECT_EQ(readAll(out), "previous picture");
    std::vector<std::string> left;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{"log.txt", name}));  // no temporary file
}

TEST_P(Interrupt, LeavesTheDestinationUntouched) { interruptRender(GetParam(), dir_, {}); }

// A poster (rendered in bands of 128 rows within 2 MiB) has begun its temporary file: it is removed.
TEST_P(Interrupt, LeavesTheDestinationUntouchedByAPoster) { interruptRender(GetParam(), dir_, {"--max-memory", "2m"}); }

// An EXR poster (bands of 64 rows within 3 MiB) and one of every AOV layer (80 rows within 10 MiB).
TEST_P(Interrupt, LeavesTheDestinationUntouchedByAnExrPoster) {
    interruptRender(GetParam(), dir_, {"--max-memory", "3m"}, "out.exr");
    interruptRender(GetParam(), dir_, {"--max-memory", "10m", "--aov", "all"}, "out.exr");
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupt, testing::Values(SIGINT, SIGTERM),
                         [](const testing::TestParamInfo<int>& info) { return info.param == SIGINT ? "Sigint" : "Sigterm"; });

// The output may not be a file the scene reads: a picture name hard-linked to the scene's mesh
// is refused before rendering, and the mesh keeps its bytes.
TEST(NothingLost, TheOutputIsNeverAnInputOfTheScene) {
    const fs::path dir = fs::path(testing::TempDir()) / ("raycast-inputs-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string mesh = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    { std::ofstream(dir / "m.obj") << mesh; }
    { std::ofstream(dir / "s.scene") << "Camera { Position = 0.3, 0.3, -3; LookAt = 0.3, 0.3, 0; }\nMesh { File = \"m.obj\"; }\n"; }
    fs::create_hard_link(dir / "m.obj", dir / "out.png");
    const std::string command = std::string(RAYCAST_CLI) + " render " + (dir / "s.scene").string() + " -o " +
                                (dir / "out.png").string() + " --width 8 --height 8 --quiet 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string output;
    char buffer[4096];
    for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
    const int status = pclose(pipe);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << output;
    EXPECT_NE(output.find("a file the scene reads"), std::string::npos) << output;
    EXPECT_EQ(readAll(dir / "m.obj"), mesh);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace raycast
