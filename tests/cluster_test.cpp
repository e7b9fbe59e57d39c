// `mpirun -np N raycast render` as a user runs it on one machine: the picture has the bytes of a
// one-process render at any number of ranks and threads, and a rank that dies ends the job with
// a non-zero status and no output. Built when raycast is built with MPI.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "run_command.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

// This test process's folder for Open MPI's session directories (mpirunOptions), made at its
// first job and removed when the process ends.
const std::string& sessionBase() {
    struct Folder {
        fs::path path = fs::path(testing::TempDir()) / ("raycast-ompi-" + std::to_string(getpid()));
        Folder() { fs::create_directories(path); }
        ~Folder() {
            std::error_code ignored;  // a job's leftovers must not fail the process's exit
            fs::remove_all(path, ignored);
        }
    };
    static const Folder folder;
    static const std::string name = folder.path.string();
    return name;
}

// mpirun's command line before raycast's: CI runs as root, which mpirun refuses unless told;
// --oversubscribe lets 4 ranks share 2 cores. PMIX_MCA_gds=hash: Debian 12's mpirun (Open MPI
// 4.1 over PMIx 4.2) deadlocks in its PMIx server's finalize, after every rank has ended, in
// about one job of four whose rank is killed as it starts (and more rarely later); PMIx's hash
// store instead of its shared-memory one does not (docs/cluster.md, "A rank that dies"). Under AddressSanitizer (the asan test preset sets
// ASAN_OPTIONS) the ranks unwind the stack of every allocation in full, through Open MPI's
// libraries, which are built without frame pointers: the frame-pointer unwinder stops in them,
// and LeakSanitizer's suppressions of them (tests/sanitizers/lsan.supp) could not tell their
// allocations from raycast's. OMPI_MCA_orte_tmpdir_base: each test process's jobs keep their
// session directories under a folder of its own (sessionBase), since two mpiruns that start at
// once (ctest -j2 runs two of these tests side by side) race to make and remove the shared
// /tmp/ompi.HOST.UID, and one fails with "A call to mkdir was unable to create the desired
// directory ... File exists" (Open MPI issue 8510).
std::vector<std::string> mpirunOptions(int ranks) {
    std::vector<std::string> options = {"/usr/bin/env", "PMIX_MCA_gds=hash", "OMPI_MCA_orte_tmpdir_base=" + sessionBase(),
                                        RAYCAST_MPIEXEC, "--allow-run-as-root", "--oversubscribe"};
    if (const char* asan = std::getenv("ASAN_OPTIONS"))
        options.insert(options.end(), {"-x", std::string("ASAN_OPTIONS=") + asan + ":fast_unwind_on_malloc=0"});
    options.insert(options.end(), {"-np", std::to_string(ranks)});
    return options;
}

std::string mpirun(int ranks) {
    std::string line;
    for (const std::string& option : mpirunOptions(ranks)) line += "'" + option + "' ";
    return line;
}

CommandResult run(const std::string& command) { return runCommand(command); }

// An empty directory of this test's own: TempDir/raycast-cluster-NAME-PID, emptied if it exists.
fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::path(testing::TempDir()) / ("raycast-cluster-" + name + "-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// A job that failed left only its log in `dir`: no picture, no temporary file.
void expectOnlyTheLog(const fs::path& dir) {
    std::vector<std::string> left;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
    EXPECT_EQ(left, std::vector<std::string>{"log.txt"});
}

class Cluster : public testing::TestWithParam<std::string> {
protected:
    void SetUp() override {
        std::string name = testing::UnitTest::GetInstance()->current_test_info()->name();
        for (char& c : name)
            if (c == '/') c = '-';
        dir_ = freshDir(name);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

const std::string scenes = std::string(RAYCAST_SOURCE_DIR) + "/scenes/";

// 6 x 4 tiles with a cut column and row, 2 samples per pixel: every rank gets tiles to render.
// One frame of each scene (frame 0 of a still, frame 37 of an animation, where the camera has
// turned and a trajectory's model moved), so that an animated scene is rendered as the others.
TEST_P(Cluster, ShippedSceneHasTheBytesOfOneProcessAtOneToFourRanks) {
    const int frames = loadSceneFile(scenes + GetParam()).animation.frames;
    const int frame = frames > 1 ? std::min(37, frames - 1) : 0;
    const std::string render = std::string(RAYCAST_CLI) + " render " + scenes + GetParam() +
                               " -W 90 -H 60 -s 2 --quiet --frames " + std::to_string(frame) + ":" +
                               std::to_string(frame + 1) + " -o ";
    const auto picture = [&](const std::string& name) { return path(name + "-" + std::to_string(frame) + ".png"); };
    const CommandResult one = run(render + path("one-%d.png") + " -t 2");
    ASSERT_EQ(one.status, 0) << one.output;
    const std::string expected = readAll(picture("one"));
    ASSERT_GT(expected.size(), 100u);
    for (int ranks = 1; ranks <= 4; ++ranks) {
        const std::string name = "ranks" + std::to_string(ranks);
        const CommandResult r = run(mpirun(ranks) + render + path(name + "-%d.png") + " -t 1");
        ASSERT_EQ(r.status, 0) << ranks << " ranks:\n" << r.output;
        EXPECT_EQ(readAll(picture(name)), expected) << ranks << " ranks";
    }
    // Two threads per rank, and the float picture (the film path) at 3 ranks: for one scene, since
    // each mpirun costs a second of start-up.
    if (GetParam() != "gallery.scene") return;
    const CommandResult two = run(mpirun(2) + render + path("threads-%d.png") + " -t 2");
    ASSERT_EQ(two.status, 0) << two.output;
    EXPECT_EQ(readAll(picture("threads")), expected);
    ASSERT_EQ(run(render + path("one-%d.pfm") + " -t 2").status, 0);
    const CommandResult floats = run(mpirun(3) + render + path("three-%d.pfm") + " -t 1");
    ASSERT_EQ(floats.status, 0) << floats.output;
    const std::string pfm = "-" + std::to_string(frame) + ".pfm";
    EXPECT_EQ(readAll(path("three" + pfm)), readAll(path("one" + pfm)));
}

// Every scene the project ships (scenes/*.scene), listed when the tests are: a scene added later
// is tested too.
std::vector<std::string> shippedScenes() {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(scenes))
        if (e.path().extension() == ".scene") names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(ClusterScenes, AreListed) { EXPECT_GE(shippedScenes().size(), 13u); }

INSTANTIATE_TEST_SUITE_P(Scenes, Cluster, testing::ValuesIn(shippedScenes()),
                         [](const testing::TestParamInfo<std::string>& info) {
                             std::string name = fs::path(info.param).stem().string();
                             std::erase(name, '-');  // a test name holds letters and digits only
                             return name;
                         });

// An animation of 5 frames across 2 and 3 ranks (frames dealt), and its one frame of --frames
// across 2 ranks (tiles dealt): each frame has the bytes of the frames rendered one by one.
TEST(ClusterAnimation, FramesAcrossRanksAreTheFramesRenderedOneByOne) {
    const fs::path dir = freshDir("animation");
    std::ofstream(dir / "t.scene") << "Image { Width = 40; Height = 30; Samples = 2; }\n"
                                      "Camera { Position = 0, 10, -60; LookAt = 0, 0, 0; }\n"
                                      "Animation { Frames = 5; Orbit = 360; }\n"
                                      "Keyframe { Frame = 4; Camera.FieldOfView = 30; }\n"
                                      "Light { Position = 0, 240, -100; }\n"
                                      "Sphere { Center = 20, 0, 0; Radius = 9; }\n"
                                      "Sphere { Center = -20, 0, 0; Radius = 12; }\n";
    const std::string render = std::string(RAYCAST_CLI) + " render " + (dir / "t.scene").string() + " -q -t 1 -o ";
    for (int k = 0; k < 5; ++k) {
        const std::string frame = std::to_string(k);
        ASSERT_EQ(run(render + (dir / ("one-%d.png")).string() + " --frames " + frame + ":" + std::to_string(k + 1))
                      .status,
                  0);
    }
    for (int ranks : {2, 3}) {
        const std::string prefix = "ranks" + std::to_string(ranks) + "-";
        const CommandResult r = run(mpirun(ranks) + render + (dir / (prefix + "%d.png")).string() + " --stats");
        ASSERT_EQ(r.status, 0) << r.output;
        EXPECT_NE(r.output.find("frames dealt"), std::string::npos) << r.output;
        for (int k = 0; k < 5; ++k)
            EXPECT_EQ(readAll(dir / (prefix + std::to_string(k) + ".png")),
                      readAll(dir / ("one-" + std::to_string(k) + ".png")))
                << ranks << " ranks, frame " << k;
    }
    const CommandResult tiles = run(mpirun(2) + render + (dir / "tiles-%d.png").string() + " --frames 3:4 --stats");
    ASSERT_EQ(tiles.status, 0) << tiles.output;
    EXPECT_NE(tiles.output.find("tiles dealt"), std::string::npos) << tiles.output;
    EXPECT_EQ(readAll(dir / "tiles-3.png"), readAll(dir / "one-3.png"));
    EXPECT_FALSE(fs::exists(dir / "tiles-2.png"));
    fs::remove_all(dir);
}

// A molecular trajectory of 4 models dealt over 2 and 3 ranks, each rank building the models of
// the frames it gets: every frame has the bytes of the frames rendered one by one.
TEST(ClusterAnimation, TrajectoryFramesAcrossRanksAreTheFramesRenderedOneByOne) {
    const fs::path dir = freshDir("trajectory");
    {
        std::ofstream xyz(dir / "t.xyz");
        for (int k = 0; k < 4; ++k)
            xyz << "3\nmodel " << k + 1 << "\nC " << 0.3 * k << " 0 0\nO 1.3 " << 0.2 * k << " 0\nN -1.2 0 " << 0.4 * k << "\n";
    }
    std::ofstream(dir / "t.scene") << "Image { Width = 40; Height = 30; Samples = 2; }\n"
                                      "Camera { Position = 0, 1, -8; LookAt = 0, 0, 0; }\n"
                                      "Light { Position = 5, 20, -20; }\n"
                                      "Blob { Threshold = 0.3; File = \"t.xyz\"; }\n";
    const std::string render = std::string(RAYCAST_CLI) + " render " + (dir / "t.scene").string() + " -q -t 1 -o ";
    for (int k = 0; k < 4; ++k)
        ASSERT_EQ(run(render + (dir / "one-%d.png").string() + " --frames " + std::to_string(k) + ":" +
                      std::to_string(k + 1))
                      .status,
                  0);
    for (int ranks : {2, 3}) {
        const std::string prefix = "ranks" + std::to_string(ranks) + "-";
        const CommandResult r = run(mpirun(ranks) + render + (dir / (prefix + "%d.png")).string());
        ASSERT_EQ(r.status, 0) << r.output;
        for (int k = 0; k < 4; ++k)
            EXPECT_EQ(readAll(dir / (prefix + std::to_string(k) + ".png")),
                      readAll(dir / ("one-" + std::to_string(k) + ".png")))
                << ranks << " ranks, frame " << k;
    }
    EXPECT_NE(readAll(dir / "one-0.png"), readAll(dir / "one-3.png"));
    fs::remove_all(dir);
}

// The processes whose parent is `parent`.
std::vector<pid_t> childrenOf(pid_t parent) {
    std::vector<pid_t> children;
    for (const fs::directory_entry& entry : fs::directory_iterator("/proc")) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::ifstream stat(entry.path() / "stat");
        std::string pid, comm, state;
        pid_t ppid = 0;
        if (stat >> pid >> comm >> state >> ppid && ppid == parent) children.push_back(std::stoi(name));
    }
    return children;
}

// The pid of the rank `rank` among mpirun's children (each has OMPI_COMM_WORLD_RANK set), or 0.
pid_t rankProcess(pid_t mpirunPid, int rank) {
    const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
    for (const pid_t child : childrenOf(mpirunPid)) {
        const std::string env = readAll(fs::path("/proc") / std::to_string(child) / "environ");
        for (std::size_t at = 0; at < env.size(); at = env.find('\0', at) + 1) {
            if (env.compare(at, wanted.size() + 1, wanted + '\0') == 0) return child;
            if (env.find('\0', at) == std::string::npos) break;
        }
    }
    return 0;
}

// The pid of mpirun's child of rank `rank` once it runs raycast (before its exec it is not yet the
// rank), or 0 at `deadline`.
pid_t runningRank(pid_t mpirunPid, int rank, std::chrono::steady_clock::time_point deadline) {
    pid_t found = 0;
    while (!(found = rankProcess(mpirunPid, rank)) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const fs::path exe = fs::path("/proc") / std::to_string(found) / "exe";
    std::error_code error;
    while (found && fs::read_symlink(exe, error).filename() != fs::path(RAYCAST_CLI).filename())
        if (std::chrono::steady_clock::now() > deadline) return 0;
        else std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return found;
}

// Whether `pid` is gone or a zombie, not yet reaped by its parent.
bool ended(pid_t pid) {
    std::ifstream stat(fs::path("/proc") / std::to_string(pid) / "stat");
    std::string id, comm, state;
    return !(stat >> id >> comm >> state) || state == "Z";
}

// Whether every child of mpirun (its ranks) has ended (gone, or a zombie) by `deadline`.
bool ranksEnded(pid_t mpirunPid, std::chrono::steady_clock::time_point deadline) {
    while (true) {
        const std::vector<pid_t> children = childrenOf(mpirunPid);
        if (std::all_of(children.begin(), children.end(), ended)) return true;
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

// mpirun's end (its status), or its kill when it has not ended by `deadline` (nullopt).
std::optional<int> jobEnd(pid_t pid, std::chrono::steady_clock::time_point deadline) {
    int status = 0;
    pid_t done = 0;
    while ((done = waitpid(pid, &status, WNOHANG)) == 0 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (done == pid) return status;
    for (const pid_t rank : childrenOf(pid)) kill(rank, SIGKILL);
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return std::nullopt;
}

// How a job ends after one of its ranks died or was told to stop: whether every rank ended
// within `bound` (raycast's part), and mpirun's status after it. Debian 12's mpirun can still
// deadlock in its PMIx server's finalize once every rank is gone, even with PMIx's hash store (one
// CI run in many; docs/cluster.md, "A rank that dies"): then it is ended here and the status,
// which it never gives, is nullopt.
struct JobOutcome {
    bool ranksEnded = false;
    std::optional<int> status;
};
JobOutcome jobOutcome(pid_t pid, std::chrono::seconds bound) {
    JobOutcome outcome;
    outcome.ranksEnded = ranksEnded(pid, std::chrono::steady_clock::now() + bound);
    const auto grace = outcome.ranksEnded ? std::chrono::seconds(15) : std::chrono::seconds(0);
    outcome.status = jobEnd(pid, std::chrono::steady_clock::now() + grace);
    if (outcome.ranksEnded && !outcome.status)
        std::cerr << "mpirun did not exit after all its ranks had ended (its PMIx finalize deadlock)\n";
    return outcome;
}

// Far more work than the tests wait for.
std::vector<std::string> longRender(int ranks, const fs::path& out) {
    std::vector<std::string> command = mpirunOptions(ranks);
    command.insert(command.end(), {RAYCAST_CLI, "render", scenes + "gallery.scene", "-o", out.string(), "-W", "1024",
                                   "-H", "1024", "-s", "1024", "-t", "1", "--quiet"});
    return command;
}

// Rank 1 killed as it starts, while MPI still starts (MPI_Init runs on a thread of its own beside
// the scene's load and the first tiles, and takes longer than these) or well into the render:
// either way the job ends, non-zero, naming the rank, without output. mpirun ends the others a
// second or two after the death (SIGTERM, then SIGKILL); 30 s leave room for a loaded machine.
class ClusterKill : public testing::TestWithParam<int> {};

TEST_P(ClusterKill, KilledRankEndsTheJobWithoutOutput) {
    const fs::path dir = freshDir("kill-" + std::to_string(GetParam()));
    const fs::path out = dir / "out.png", log = dir / "log.txt";
    const pid_t pid = spawnLogged(longRender(3, out), log);
    ASSERT_NE(pid, 0);
    const pid_t victim = runningRank(pid, 1, std::chrono::steady_clock::now() + std::chrono::seconds(60));
    if (victim == 0) jobEnd(pid, std::chrono::steady_clock::now());
    ASSERT_NE(victim, 0) << readAll(log);
    std::this_thread::sleep_for(std::chrono::milliseconds(GetParam()));
    ASSERT_EQ(kill(victim, SIGKILL), 0);

    const JobOutcome end = jobOutcome(pid, std::chrono::seconds(30));
    const std::string output = readAll(log);
    ASSERT_TRUE(end.ranksEnded) << "a rank did not end after rank 1 was killed\n" << output;
    if (end.status) EXPECT_TRUE(!WIFEXITED(*end.status) || WEXITSTATUS(*end.status) != 0) << output;
    // mpirun says it ended the job ("mpirun noticed that process rank 1 ... exited on signal 9"
    // follows, but not when the rank died before it called on mpirun's PMIx server, which under
    // load can be later than 150 ms).
    EXPECT_NE(output.find("the job has been aborted"), std::string::npos) << output;
    expectOnlyTheLog(dir);
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(ClusterFailure, ClusterKill, testing::Values(0, 150, 1500),
                         [](const testing::TestParamInfo<int>& info) {
                             return info.param == 0     ? std::string("AsItStarts")
                                    : info.param < 1000 ? std::string("WhileMpiStarts")
                                                        : std::string("IntoTheRender");
                         });

// Whether `pid` handles SIGTERM (its handler is installed): /proc's SigCgt, a mask in hex.
bool catchesSigterm(pid_t pid) {
    std::ifstream status(fs::path("/proc") / std::to_string(pid) / "status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (SIGTERM - 1)) & 1;
    return false;
}

// Rank 1 stopped (SIGSTOP) as soon as it runs, so that MPI cannot start on rank 0 (nor, had it,
// rank 0 hear from rank 1), then rank 0 told to stop as mpirun tells a rank (SIGTERM), once it
// handles the signal: rank 0 ends by itself at once, saying so, and nothing is written; mpirun
// then ends the job. A rank that waited for MPI, or for rank 1, would never end: no rank died,
// so mpirun would not end it either. 10 s leave room for a loaded machine (rank 0 finishes the
// tile it renders, a fraction of a second).
TEST(ClusterFailure, ARankToldToStopWhileAPeerIsMissingEndsAtOnce) {
    const fs::path dir = freshDir("stop");
    const fs::path out = dir / "out.png", log = dir / "log.txt";
    const pid_t pid = spawnLogged(longRender(2, out), log);
    ASSERT_NE(pid, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    const pid_t missing = runningRank(pid, 1, deadline);
    if (missing) kill(missing, SIGSTOP);
    const pid_t told = missing ? runningRank(pid, 0, deadline) : 0;
    while (told && !catchesSigterm(told) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (!told || !catchesSigterm(told)) jobEnd(pid, std::chrono::steady_clock::now());
    ASSERT_NE(missing, 0) << readAll(log);
    ASSERT_TRUE(told && catchesSigterm(told)) << readAll(log);
    ASSERT_EQ(kill(told, SIGTERM), 0);

    const auto bound = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!ended(told) && std::chrono::steady_clock::now() < bound)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const bool toldEnded = ended(told);
    kill(missing, SIGCONT);  // as mpirun does before it ends a rank
    const JobOutcome end = jobOutcome(pid, std::chrono::seconds(30));
    const std::string output = readAll(log);
    EXPECT_TRUE(toldEnded) << "rank 0 did not end within 10 s of its SIGTERM\n" << output;
    ASSERT_TRUE(end.ranksEnded) << "the job's ranks did not end\n" << output;
    if (end.status) EXPECT_TRUE(!WIFEXITED(*end.status) || WEXITSTATUS(*end.status) != 0) << output;
    EXPECT_NE(output.find("raycast: interrupted, '" + out.string() + "' left unchanged"), std::string::npos) << output;
    expectOnlyTheLog(dir);
    fs::remove_all(dir);
}

// Every rank fails to read the scene before MPI has started: each says why and the job ends,
// non-zero, with nothing written.
TEST(ClusterFailure, AnErrorBeforeMpiHasStartedEndsTheJob) {
    const fs::path dir = freshDir("error");
    {
        std::ofstream bad(dir / "bad.scene");
        bad << "Camera {\n  Position 0 0 oops;\n}\n";
    }
    const CommandResult r = run(mpirun(2) + RAYCAST_CLI + " render " + (dir / "bad.scene").string() + " -o " +
                                (dir / "out.png").string());
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("bad.scene:2:"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace raycast
