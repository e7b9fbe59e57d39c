// The rays line of `raycast render --stats`: every ray the picture asks for, primary samples
// answered by a tile's frustum test without being cast included, with the cast and the skipped
// counts beside it (docs/speed.md, "The rays line of --stats").
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>

#include "run_command.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

// The count and the Mrays/s of the --stats line that starts with `label`; false when it is missing.
bool statsLine(const std::string& output, const std::string& label, std::uint64_t& count, double& mrays) {
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string first;
        words >> first;
        if (first != label) continue;
        words >> count;
        mrays = 0;
        if (label != "skipped") words >> mrays;
        return static_cast<bool>(words);
    }
    return false;
}

TEST(StatsRaysLine, CountsEveryPrimarySampleCastOrSkippedAndEveryOtherRay) {
    const fs::path out = fs::path(testing::TempDir()) / ("raycast-stats-rays-" + std::to_string(getpid()) + ".png");
    // The notes' example at 64 x 48: 12 tiles of 16 x 16, the sphere in the middle ones, so
    // that the corner tiles meet nothing; its mirror's reflection rays are cast besides.
    const int width = 64, height = 48;
    const CommandResult r =
        runCommand(std::string(RAYCAST_CLI) + " render " + RAYCAST_SOURCE_DIR + "/scenes/notes-example.scene -o " +
                   out.string() + " -W " + std::to_string(width) + " -H " + std::to_string(height) + " --stats --quiet");
    fs::remove(out);
    ASSERT_EQ(r.status, 0) << r.output;
    std::uint64_t all = 0, cast = 0, skipped = 0;
    double allRate = 0, castRate = 0, unused = 0;
    ASSERT_TRUE(statsLine(r.output, "rays", all, allRate)) << r.output;
    ASSERT_TRUE(statsLine(r.output, "cast", cast, castRate)) << r.output;
    ASSERT_TRUE(statsLine(r.output, "skipped", skipped, unused)) << r.output;
    EXPECT_GT(skipped, 0u) << r.output;            // some tiles meet nothing
    EXPECT_EQ(all, cast + skipped) << r.output;    // every primary sample, cast or not, and every other ray
    EXPECT_GT(all, std::uint64_t{width} * height) << r.output;  // the samples and the reflection and shadow rays
    EXPECT_LT(skipped, std::uint64_t{width} * height) << r.output;
    EXPECT_GT(allRate, castRate) << r.output;      // one render time for both figures
    EXPECT_NE(r.output.find("every primary sample"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace raycast
