// The command's modules loaded on demand (app/module_loader.h): a PNG render loads neither
// OpenEXR, Open MPI nor libepoxy (each costs every process that loads it milliseconds of CPU:
// docs/speed.md), an .exr picture loads the EXR module, and a command whose module is missing says which and
// where it looked. The dynamic loader's own log (LD_DEBUG=files) says what a process loaded.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "run_command.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

const std::string kScene = std::string(RAYCAST_SOURCE_DIR) + "/scenes/notes-style.scene";

class CommandModules : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("raycast-modules-" + std::to_string(getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    // The command's run with the loader's log of every library it loaded.
    static CommandResult loading(const std::string& command, const std::string& args) {
        return runCommand("LD_DEBUG=files " + command + " " + args);
    }

    fs::path dir_;
};

TEST_F(CommandModules, APngRenderLoadsNeitherOpenExrNorOpenMpiNorTheGpuRenderer) {
    const CommandResult r = loading(RAYCAST_CLI, "render " + kScene + " -W 32 -H 18 --quiet -o " + path("a.png"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("libpng"), std::string::npos) << "the loader's log lacks the libraries loaded:\n" << r.output;
    EXPECT_EQ(r.output.find("libOpenEXR"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("libmpi"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("libepoxy"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("raycast-exr.so"), std::string::npos) << r.output;
}

TEST_F(CommandModules, AnExrPictureLoadsTheExrModule) {
    const CommandResult r = loading(RAYCAST_CLI, "render " + kScene + " -W 32 -H 18 --quiet -o " + path("a.exr"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("raycast-exr.so"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("libOpenEXR"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("libmpi"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(path("a.exr")));
}

// A copy of the command without its modules beside it, or installed where it would look.
TEST_F(CommandModules, AMissingModuleIsAnErrorNamingItAndWhereItLooked) {
    const fs::path lone = dir_ / "bin" / "raycast";
    fs::create_directories(lone.parent_path());
    fs::copy_file(RAYCAST_CLI, lone);
    const CommandResult exr = runCommand(lone.string() + " render " + kScene + " -W 32 -H 18 --quiet -o " + path("a.exr"));
    EXPECT_EQ(exr.status, 1);
    EXPECT_NE(exr.output.find("the EXR module raycast-exr.so could not be loaded"), std::string::npos) << exr.output;
    EXPECT_NE(exr.output.find((dir_ / "bin" / "raycast-exr.so").string()), std::string::npos) << exr.output;
    EXPECT_FALSE(fs::exists(path("a.exr")));
    // A PNG needs no module.
    const CommandResult png = runCommand(lone.string() + " render " + kScene + " -W 32 -H 18 --quiet -o " + path("a.png"));
    EXPECT_EQ(png.status, 0) << png.output;
    EXPECT_TRUE(fs::exists(path("a.png")));
}

}  // namespace
}  // namespace raycast
