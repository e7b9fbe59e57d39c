// The catalogue of bad inputs (tests/bad_inputs/, docs/reliability.md): every file there with a
// NAME.expected beside it must fail with exactly that message, file:line:column included (file
// names relative to the catalogue). Scenes go through loadSceneFile and the command line, mesh
// files through loadMeshFile, molecule files through loadMolecule.
//
// RAYCAST_RECORD_BAD_INPUTS=1 writes the .expected files from what the code says now (for a new
// entry: read what it wrote before committing it).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/load_mesh.h"
#include "scene/load_molecule.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

const std::string catalogue = std::string(RAYCAST_SOURCE_DIR) + "/tests/bad_inputs";

bool recording() {
    const char* record = std::getenv("RAYCAST_RECORD_BAD_INPUTS");
    return record && *record == '1';
}

std::vector<std::string> entries() {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(catalogue)) {
        const fs::path p = e.path();
        if (p.extension() == ".expected" || p.extension() == ".md") continue;
        if (recording() || fs::exists(fs::path(p).replace_extension(".expected")))
            names.push_back(p.filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The message with the catalogue's folder taken out of every path in it.
std::string relative(std::string message) {
    const std::string prefix = catalogue + "/";
    for (std::size_t at; (at = message.find(prefix)) != std::string::npos;) message.erase(at, prefix.size());
    while (!message.empty() && message.back() == '\n') message.pop_back();
    return message;
}

std::string errorOf(const std::string& name) {
    const std::string path = catalogue + "/" + name;
    const std::string ext = fs::path(name).extension().string();
    try {
        if (ext == ".scene") loadSceneFile(path);
        else if (ext == ".obj" || ext == ".ply" || ext == ".off") loadMeshFile(path);
        else if (ext == ".xyz" || ext == ".pdb" || ext == ".cif") loadMolecule(path, path);
        else return "unknown kind of entry '" + ext + "'";
    } catch (const Error& e) {
        return relative(e.what());
    }
    return "no error";
}

std::string expectedFor(const std::string& name) {
    return relative(readText(fs::path(catalogue) / fs::path(name).replace_extension(".expected")));
}

class BadInput : public testing::TestWithParam<std::string> {};

TEST_P(BadInput, GivesItsExactMessage) {
    const std::string& name = GetParam();
    const std::string actual = errorOf(name);
    if (recording()) {
        std::ofstream(fs::path(catalogue) / fs::path(name).replace_extension(".expected")) << actual << "\n";
        return;
    }
    EXPECT_EQ(actual, expectedFor(name));
    EXPECT_NE(actual.find(": error: "), std::string::npos) << "every message names where it is";
}

std::vector<std::string> sceneEntries() {
    std::vector<std::string> scenes;
    for (const std::string& name : entries())
        if (fs::path(name).extension() == ".scene") scenes.push_back(name);
    return scenes;
}

class BadSceneCli : public testing::TestWithParam<std::string> {};

// The command prints the same message, exits 1, and writes nothing.
TEST_P(BadSceneCli, PrintsItAndWritesNothing) {
    const fs::path dir = fs::path(testing::TempDir()) / ("raycast-bad-" + std::to_string(getpid()));
    fs::create_directories(dir);
    const fs::path out = dir / (fs::path(GetParam()).stem().string() + ".png");
    const std::string command =
        std::string(RAYCAST_CLI) + " render '" + catalogue + "/" + GetParam() + "' -o '" + out.string() + "' --quiet 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string output;
    std::array<char, 4096> buffer;
    for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) output.append(buffer.data(), n);
    const int status = pclose(pipe);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << output;
    EXPECT_EQ(relative(output), expectedFor(GetParam()));
    EXPECT_FALSE(fs::exists(out));
    fs::remove(out);
}

std::string testName(const testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, testing::ValuesIn(entries()), testName);
INSTANTIATE_TEST_SUITE_P(Catalogue, BadSceneCli, testing::ValuesIn(sceneEntries()), testName);

TEST(BadInputs, TheCatalogueHoldsAtLeastFiftyEntries) { EXPECT_GE(entries().size(), 50u); }

}  // namespace
}  // namespace raycast
