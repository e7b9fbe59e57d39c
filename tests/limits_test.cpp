// The limits of scene/limits.h and the expression and block nesting limits: each hostile input
// gets an error that names the limit (docs/limits.md), at the key or block that exceeds it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <fmt/core.h>

#include "core/error.h"
#include "geometry/expr.h"
#include "scene/limits.h"
#include "scene/memory_budget.h"
#include "scene/load_mesh.h"
#include "scene/load_molecule.h"
#include "scene/load_scene.h"
#include "scene/parser.h"

namespace raycast {
namespace {

std::string errorOf(const std::string& text) {
    try {
        loadSceneText(text, "l.scene");
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(Limits, ImageSideSamplesAndDepthNameTheirLimit) {
    EXPECT_EQ(errorOf("Image { Width = 1000001; }"),
              "l.scene:1:17: error: 'Width' must be at most 1000000 (the image size limit), found 1000001");
    EXPECT_EQ(errorOf("Image {\n Height = 2000000; }"),
              "l.scene:2:11: error: 'Height' must be at most 1000000 (the image size limit), found 2000000");
    EXPECT_EQ(errorOf("Image { Samples = 65537; }"),
              "l.scene:1:19: error: 'Samples' must be at most 65536 (the samples limit), found 65537");
    EXPECT_EQ(errorOf("Image { MaxDepth = 65; }"),
              "l.scene:1:20: error: 'MaxDepth' must be at most 64 (the reflection depth limit), found 65");
    // At the limits themselves, with a small total, everything is accepted.
    EXPECT_EQ(errorOf("Image { Width = 1000000; Height = 1; Samples = 1; MaxDepth = 64; }"), "no error");
    EXPECT_EQ(errorOf("Image { Width = 1; Height = 1; Samples = 65536; }"), "no error");
}

// The picture's memory is the render command's to check (it depends on the output format), so
// a poster's size is not an error in the scene; samples per image bound the time.
TEST(Limits, SamplesPerImage) {
    EXPECT_EQ(errorOf("Image { Width = 32768; Height = 32768; }"), "no error");
    EXPECT_EQ(errorOf("Image { Width = 4096; Height = 4096; Samples = 512; }"),
              "l.scene:1:1: error: 16777216 pixels x 512 samples = 8589934592 samples exceeds the limit of 4294967296 "
              "samples per image");
    EXPECT_EQ(errorOf("Image { Width = 8192; Height = 8192; Samples = 64; }"), "no error");
}

TEST(Limits, LightsPerScene) {
    std::string text;
    for (std::size_t i = 0; i < maxLights; ++i) text += "Light { Position = 0, 1, 0; }\n";
    EXPECT_EQ(errorOf(text), "no error");
    text += "Light { Position = 0, 1, 0; }\n";
    EXPECT_EQ(errorOf(text), fmt::format("l.scene:{}:1: error: too many lights: the limit is 4096 Light blocks",
                                         maxLights + 1));
}

// Objects are bounded by the memory estimate, not by a count: the old limit of 100,000 is
// passed, and a bound of ten objects' estimate refuses the eleventh, at its block.
TEST(Limits, ObjectsFollowTheMemoryBound) {
    std::string text;
    for (int i = 0; i <= 100'000; ++i) text += "Plane{Normal=0,1,0;}\n";
    EXPECT_EQ(errorOf(text), "no error");
    const std::uint64_t perPlane = estimatedObjectBytes(sizeof(Plane));
    MemoryBudget memory(10 * perPlane);
    try {
        loadSceneText(text, "l.scene", ".", memory);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.what(), fmt::format("l.scene:11:1: error: the scene of 11 objects needs about {} of memory, more than "
                                        "the {} available (--max-memory sets the bound)",
                                        formatBytes(11 * perPlane), formatBytes(10 * perPlane)));
    }
    MemoryBudget option(10 * perPlane, true);  // as --max-memory sets it
    try {
        loadSceneText(text, "l.scene", ".", option);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.what(), fmt::format("l.scene:11:1: error: the scene of 11 objects needs about {} of memory, more than "
                                        "the {} that --max-memory allows",
                                        formatBytes(11 * perPlane), formatBytes(10 * perPlane)));
    }
    MemoryBudget enough(11 * perPlane);
    EXPECT_NO_THROW(loadSceneText("Plane{Normal=0,1,0;}\n", "l.scene", ".", enough));
    EXPECT_EQ(enough.estimate(), perPlane);
}

TEST(Limits, MemoryFigures) {
    EXPECT_GT(availableMemory(), 0u);
    EXPECT_EQ(formatBytes(512), "512 B");
    EXPECT_EQ(formatBytes(1536), "1.5 KiB");
    EXPECT_EQ(formatBytes(std::uint64_t{3} << 30), "3.0 GiB");
    EXPECT_EQ(formatBytes((std::uint64_t{1} << 40) * 5 / 2), "2.5 TiB");
}

TEST(Limits, BlockNesting) {
    std::string text;
    for (std::size_t i = 0; i <= maxBlockDepth; ++i) text += "B {\n";
    EXPECT_EQ(errorOf(text), "l.scene:65:1: error: blocks nested more than 64 deep");
}

// A regular file is mapped, whatever its size; what cannot be mapped (a pipe, a device that
// never ends) is read within the memory bound.
TEST(Limits, SceneFileFromADevice) {
    MemoryBudget memory(1 << 20);
    try {
        loadSceneFile("/dev/zero", memory);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "/dev/zero: error: the scene file needs more memory than the 1.0 MiB available "
                               "(--max-memory sets the bound)");
    }
}

// An editor or exporter saving a file may truncate it and write it again while a load reads it
// (the viewer reloads on every change). The load then gets the whole file, a part of it (a
// syntax error or a smaller scene) or the error that it changed, but the process never dies: a
// mapped file cut short under the parser raised SIGBUS. `load(path)` loads the file; `name`
// ends in the file's extension.
template <class Load>
void expectRewrittenFileIsNeverACrash(const std::string& name, const std::string& text, Load&& load) {
    const std::filesystem::path file =
        std::filesystem::path(testing::TempDir()) / ("raycast-rewritten-" + std::to_string(getpid()) + name);
    std::ofstream(file) << text;
    std::atomic<bool> stop{false};
    std::thread writer([&] {
        while (!stop.load()) std::ofstream(file) << text;  // truncates, then writes
    });
    int loaded = 0, changed = 0, cut = 0;
    for (int i = 0; i < 40; ++i) {
        try {
            load(file.string());
            ++loaded;
        } catch (const Error& e) {
            const std::string message = e.what();
            if (message.find("changed while it was being read") != std::string::npos) ++changed;
            else if (message.starts_with(file.string() + ":")) ++cut;
        }
    }
    stop.store(true);
    writer.join();
    std::filesystem::remove(file);
    EXPECT_EQ(loaded + changed + cut, 40) << loaded << " loaded, " << changed << " changed, " << cut << " cut";
}

TEST(Limits, SceneFileRewrittenWhileLoadedIsNeverACrash) {
    std::string text;
    for (int i = 0; i < 20000; ++i) text += fmt::format("Sphere {{ Center = {}, 0, 0; Radius = 0.4; }}\n", i);
    expectRewrittenFileIsNeverACrash(".scene", text, [](const std::string& path) { loadSceneFile(path); });
}

TEST(Limits, MeshFileRewrittenWhileLoadedIsNeverACrash) {
    std::string text;
    for (int i = 0; i < 20000; ++i) text += fmt::format("v {} 0 0\nv {} 1 0\nv {} 0 1\nf -3 -2 -1\n", i, i, i);
    expectRewrittenFileIsNeverACrash(".obj", text, [](const std::string& path) { loadMeshFile(path); });
}

// Sparse files: the size is checked before anything is read.
TEST(Limits, MeshAndMoleculeFileSize) {
    const std::filesystem::path dir = testing::TempDir();
    const std::filesystem::path mesh = dir / "raycast-limits-big.ply", molecule = dir / "raycast-limits-big.xyz";
    std::ofstream(mesh).put('p');
    std::ofstream(molecule).put('1');
    std::filesystem::resize_file(mesh, maxMeshFileBytes + 1);
    std::filesystem::resize_file(molecule, 2 << 20);
    try {
        loadMeshFile(mesh.string());
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.what(), mesh.string() + ": error: mesh file is larger than the limit of 1024 MiB");
    }
    try {
        MemoryBudget memory(1 << 20);
        loadMolecule(molecule.string(), "big.xyz", {}, memory);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "big.xyz: error: the molecule file needs about 2.0 MiB of memory, more than the 1.0 MiB "
                               "available (--max-memory sets the bound)");
    }
    std::filesystem::remove(mesh);
    std::filesystem::remove(molecule);
}

// A molecule's atoms are charged to the memory estimate once they are read: ten atoms of
// estimatedAtomBytes each do not fit in 2 KiB, one does.
TEST(Limits, MoleculeAtomsJoinTheMemoryEstimate) {
    const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / "raycast-limits-atoms.xyz";
    const auto atoms = [&](int count) {
        std::ofstream out(file);
        out << count << "\ncomment\n";
        for (int i = 0; i < count; ++i) out << "C " << i << " 0 0\n";
    };
    atoms(10);
    try {
        MemoryBudget memory(2 << 10);
        loadMolecule(file.string(), "ten.xyz", {}, memory);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "ten.xyz: error: the molecule of 10 atoms needs about 3.9 KiB of memory, more than the "
                               "2.0 KiB available (--max-memory sets the bound)");
    }
    atoms(1);
    MemoryBudget memory(2 << 10);
    EXPECT_EQ(loadMolecule(file.string(), "one.xyz", {}, memory).atoms.size(), 1u);
    EXPECT_EQ(memory.estimate(), estimatedAtomBytes);
    std::filesystem::remove(file);
}

std::string exprError(const std::string& text) {
    try {
        compileExpression(text, SourceLocation{"f.scene", 3, 10});
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(Limits, ExpressionNestingAndLength) {
    const std::string deep = std::string(64, '(') + "x" + std::string(64, ')');
    EXPECT_EQ(exprError(deep), "no error");
    EXPECT_EQ(exprError("(" + deep + ")"), "f.scene:3:75: error: in Function: the function is nested more than 64 deep");
    // Signs and powers nest too; a million of them must not overflow the stack.
    EXPECT_EQ(exprError(std::string(65, '-') + "x"), "f.scene:3:75: error: in Function: the function is nested more than 64 deep");
    EXPECT_EQ(exprError(std::string(100000, '(')),
              "f.scene:3:10: error: in Function: the function is longer than the limit of 4096 characters");
    std::string powers = "x";
    for (int i = 0; i < 70; ++i) powers += "^x";
    EXPECT_NE(exprError(powers).find("nested"), std::string::npos);
    std::string flat = "x";
    for (int i = 0; i < 1000; ++i) flat += "+x";
    EXPECT_EQ(exprError(flat), "no error");  // long but flat: within both limits
}

}  // namespace
}  // namespace raycast
