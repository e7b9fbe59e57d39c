// Molecular trajectories: a multi-frame .xyz and a multi-model PDB or mmCIF file give frame k of
// the animation model k (the last one past the end), and `raycast render` writes frame k with
// the bytes of a single-frame scene of model k.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "atom_site_loop.h"
#include "error_text.h"
#include "run_command.h"
#include "scene/animation.h"
#include "scene/load_molecule.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

// A small molecule (a ring of carbons and oxygens with a hydrogen) moving and breathing over the
// models: every atom in a different place in each.
struct TrajectoryAtom {
    const char* element;
    Vec3 position;
};

std::vector<TrajectoryAtom> model(int k) {
    const char* elements[] = {"C", "C", "O", "C", "N", "H"};
    std::vector<TrajectoryAtom> atoms;
    for (int i = 0; i < 6; ++i) {
        const double a = 2 * 3.14159265358979 * i / 6 + 0.2 * k, r = 1.4 + 0.1 * k;
        // Three decimals, as a PDB file holds them, so that the .xyz and the .pdb agree.
        const auto round3 = [](double v) { return std::round(v * 1000) / 1000; };
        atoms.push_back({elements[i], {round3(r * std::cos(a) + 0.3 * k), round3(r * std::sin(a)), round3(0.2 * i)}});
    }
    return atoms;
}

std::string xyzFrame(int k) {
    const std::vector<TrajectoryAtom> atoms = model(k);
    std::string text = fmt::format("{}\nmodel {}\n", atoms.size(), k + 1);
    for (const TrajectoryAtom& a : atoms)
        text += fmt::format("{} {:.3f} {:.3f} {:.3f}\n", a.element, a.position.x, a.position.y, a.position.z);
    return text;
}

std::string pdbModels(int models) {
    std::string text;
    for (int k = 0; k < models; ++k) {
        text += fmt::format("MODEL     {:4}\n", k + 1);
        int serial = 1;
        for (const TrajectoryAtom& a : model(k))
            text += fmt::format("HETATM{:5} {:<4} LIG A   1    {:8.3f}{:8.3f}{:8.3f}  1.00  0.00          {:>2}\n", serial++,
                                a.element, a.position.x, a.position.y, a.position.z, a.element);
        text += "ENDMDL\n";
    }
    return text + "END\n";
}

std::string cifModels(int models) {
    std::string text = std::string("data_t\n") + atomSiteLoop;
    for (int k = 0; k < models; ++k) {
        const std::vector<TrajectoryAtom> atoms = model(k);
        for (std::size_t i = 0; i < atoms.size(); ++i)
            text += fmt::format("HETATM {} {} {}{} . LIG A 1 {:.3f} {:.3f} {:.3f} 1 20 1 A {}\n", i + 1, atoms[i].element,
                                atoms[i].element, i + 1, atoms[i].position.x, atoms[i].position.y, atoms[i].position.z,
                                k + 1);
    }
    return text;
}

std::string scene(const std::string& file, const std::string& extra = "") {
    return "Image { Width = 40; Height = 30; Samples = 2; }\n"
           "Camera { Position = 0.5, 1, -9; LookAt = 0.5, 0, 0; }\n"
           "Light { Position = 5, 20, -20; }\n" +
           extra + "Blob { Threshold = 0.3; File = \"" + file + "\"; }\n";
}

class Trajectory : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(testing::TempDir()) / ("raycast-trajectory-" + std::to_string(getpid()) + "-" +
                                               testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
    CommandResult render(const std::string& sceneName, const std::string& out, const std::string& args = "") const {
        return runCommand(std::string(RAYCAST_CLI) + " render " + path(sceneName) + " -o " + path(out) + " -q -t 2 " + args);
    }
    fs::path dir_;
};

TEST_F(Trajectory, EveryFormatReadsEveryModel) {
    std::string xyz;
    for (int k = 0; k < 3; ++k) xyz += xyzFrame(k);
    for (const Molecule& m : {parseXyz(xyz, "t.xyz"), parseStructure(pdbModels(3), MoleculeFormat::Pdb, "t.pdb"),
                              parseStructure(cifModels(3), MoleculeFormat::Mmcif, "t.cif")}) {
        ASSERT_EQ(m.atoms.size(), 6u);
        ASSERT_EQ(m.laterModels.size(), 2u);
        EXPECT_EQ(m.atoms[2].element->symbol, "O");
        for (int k = 0; k < 3; ++k)
            for (std::size_t i = 0; i < 6; ++i)
                EXPECT_EQ(k == 0 ? m.atoms[i].position : m.laterModels[k - 1][i], model(k)[i].position) << k << " " << i;
    }
}

// Frame k of the trajectory's animation has the bytes of a scene of model k alone; Frames is the
// number of models, and a PDB file's MODELs render as the .xyz frames do.
TEST_F(Trajectory, FrameKIsTheSceneOfModelK) {
    std::string xyz;
    for (int k = 0; k < 3; ++k) {
        xyz += xyzFrame(k);
        write(fmt::format("model{}.xyz", k), xyzFrame(k));
        write(fmt::format("model{}.scene", k), scene(fmt::format("model{}.xyz", k)));
        ASSERT_EQ(render(fmt::format("model{}.scene", k), fmt::format("model{}.png", k)).status, 0);
    }
    write("t.xyz", xyz);
    write("t.pdb", pdbModels(3));
    write("xyz.scene", scene("t.xyz"));
    write("pdb.scene", scene("t.pdb"));
    EXPECT_EQ(loadSceneFile(path("xyz.scene")).animation.frames, 3);
    const CommandResult r = render("xyz.scene", "xyz-%d.png", "--stats");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("models "), std::string::npos) << r.output;  // the rebuilds' time per frame
    ASSERT_EQ(render("pdb.scene", "pdb-%d.png").status, 0);
    EXPECT_FALSE(fs::exists(path("xyz-3.png")));
    for (int k = 0; k < 3; ++k) {
        const std::string expected = readAll(path(fmt::format("model{}.png", k)));
        ASSERT_GT(expected.size(), 100u);
        EXPECT_EQ(readAll(path(fmt::format("xyz-{}.png", k))), expected) << "frame " << k;
        EXPECT_EQ(readAll(path(fmt::format("pdb-{}.png", k))), expected) << "frame " << k;
    }
    EXPECT_NE(readAll(path("model0.png")), readAll(path("model1.png")));
}

// With Frames given, the frames past the last model show the last model; --frames of a later
// frame alone builds its model at once.
TEST_F(Trajectory, FramesPastTheEndShowTheLastModel) {
    write("t.pdb", pdbModels(2));
    write("model1.xyz", xyzFrame(1));
    write("model1.scene", scene("model1.xyz"));
    write("t.scene", scene("t.pdb", "Animation { Frames = 4; }\n"));
    ASSERT_EQ(render("model1.scene", "model1.png").status, 0);
    ASSERT_EQ(render("t.scene", "t-%d.png", "--frames 3:4").status, 0);
    ASSERT_EQ(render("t.scene", "t-%d.png", "--frames 1:3").status, 0);
    const std::string expected = readAll(path("model1.png"));
    for (int k = 1; k < 4; ++k) EXPECT_EQ(readAll(path(fmt::format("t-{}.png", k))), expected) << "frame " << k;
    EXPECT_FALSE(fs::exists(path("t-0.png")));
    Scene s = loadSceneFile(path("t.scene"));
    EXPECT_EQ(trajectoryModel(s, 0), 0);
    EXPECT_EQ(trajectoryModel(s, 3), 1);
}

TEST_F(Trajectory, SceneErrorsNameTheirPlace) {
    write("three.xyz", xyzFrame(0) + xyzFrame(1) + xyzFrame(2));
    write("two.xyz", xyzFrame(0) + xyzFrame(1));
    write("counts.scene", scene("three.xyz") + "Blob { Threshold = 0.3;\n  File = \"two.xyz\"; }\n");
    EXPECT_EQ(errorText([&] { loadSceneFile(path("counts.scene")); }),
              path("counts.scene") + ":6:10: error: the file holds 2 models, but the trajectory at " +
                  path("counts.scene") + ":4:32 holds 3: the trajectories of a scene must hold as many models");
    write("csg.scene", "Union { Sphere { Center = 0, 0, 0; Radius = 1; }\n"
                       "  Blob { Threshold = 0.3; File = \"two.xyz\"; } }\n");
    EXPECT_EQ(errorText([&] { loadSceneFile(path("csg.scene")); }),
              path("csg.scene") +
                  ":2:34: error: a Blob whose file holds a trajectory (several models) cannot be a CSG operand");
    // A keyframe past the models' frames.
    write("keyframe.scene", scene("two.xyz", "Keyframe { Frame = 2; Camera.FieldOfView = 30; }\n"));
    EXPECT_EQ(errorText([&] { loadSceneFile(path("keyframe.scene")); }),
              path("keyframe.scene") + ":4:20: error: keyframe for frame 2, but the animation has 2 frames (0 to 1)");
}

}  // namespace
}  // namespace raycast
