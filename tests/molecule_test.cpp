// Molecule files (XYZ, PDB) for Blob blocks: atom counts of the shipped molecules, the element
// table, the sigma mapping, malformed files with file:line:column, and Blob scenes using them.
// gemmi's formats in depth (mmCIF, gzip, selections, colours by chain): structure_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/core.h>

#include "accel/scene_accel.h"
#include "error_of.h"
#include "scene/load_molecule.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

const std::string molecules = std::string(RAYCAST_SOURCE_DIR) + "/scenes/molecules/";

int count(const std::vector<MoleculeAtom>& atoms, std::string_view symbol) {
    int n = 0;
    for (const MoleculeAtom& a : atoms) n += a.element->symbol == symbol;
    return n;
}

TEST(MoleculeLoad, ShippedMoleculesHaveTheRightAtoms) {
    const auto water = loadMolecule(molecules + "water.xyz", "water.xyz").atoms;
    ASSERT_EQ(water.size(), 3u);
    EXPECT_EQ(count(water, "O"), 1);
    EXPECT_EQ(count(water, "H"), 2);
    EXPECT_EQ(loadMolecule(molecules + "benzene.xyz", "benzene.xyz").atoms.size(), 12u);
    const auto caffeine = loadMolecule(molecules + "caffeine.xyz", "caffeine.xyz").atoms;  // C8H10N4O2
    ASSERT_EQ(caffeine.size(), 24u);
    EXPECT_EQ(count(caffeine, "C"), 8);
    EXPECT_EQ(count(caffeine, "H"), 10);
    EXPECT_EQ(count(caffeine, "N"), 4);
    EXPECT_EQ(count(caffeine, "O"), 2);
    const auto ethanol = loadMolecule(molecules + "ethanol.pdb", "ethanol.pdb").atoms;  // HETATM, element columns
    ASSERT_EQ(ethanol.size(), 9u);
    EXPECT_EQ(count(ethanol, "C"), 2);
    EXPECT_EQ(count(ethanol, "O"), 1);
    EXPECT_DOUBLE_EQ(ethanol[2].position.x, 1.946);
    const auto glycine = loadMolecule(molecules + "glycine.pdb", "glycine.pdb").atoms;  // elements from atom names
    ASSERT_EQ(glycine.size(), 9u);
    EXPECT_EQ(count(glycine, "C"), 2);
    EXPECT_EQ(count(glycine, "N"), 1);
    EXPECT_EQ(count(glycine, "O"), 2);
    EXPECT_EQ(count(glycine, "H"), 4);
}

TEST(MoleculeLoad, XyzDetails) {
    // Atomic numbers for elements, extra columns, CRLF, and only the first frame.
    const auto atoms = parseXyz("2\r\nco\r\n6 0 0 0 extra\r\n8 1.128 0 0\r\n1\nnext frame\nH 0 0 0\n", "co.xyz");
    ASSERT_EQ(atoms.size(), 2u);
    EXPECT_EQ(atoms[0].element->symbol, "C");
    EXPECT_EQ(atoms[1].element->symbol, "O");
    EXPECT_EQ(atoms[1].position.x, 1.128);
}

TEST(MoleculeLoad, PdbReadsTheFirstModelAndCalciumNotAlphaCarbon) {
    const std::string text =
        "ATOM      1  CA  GLY A   1       1.000   2.000   3.000  1.00  0.00\n"
        "HETATM    2 CA    CA A   2       4.000   5.000   6.000  1.00  0.00\n"
        "ENDMDL\n"
        "ATOM      3  N   GLY A   1       1.000   2.000   3.000  1.00  0.00           N\n";
    const auto atoms = parseStructure(text, MoleculeFormat::Pdb, "m.pdb").atoms;
    ASSERT_EQ(atoms.size(), 2u);
    EXPECT_EQ(atoms[0].element->symbol, "C");
    EXPECT_EQ(atoms[1].element->symbol, "Ca");
    EXPECT_EQ(atoms[1].position.z, 6);
}

TEST(MoleculeElements, TableLookups) {
    ASSERT_NE(findElement("Cl"), nullptr);
    EXPECT_EQ(findElement("CL"), findElement("cl"));
    EXPECT_EQ(findElement("C")->vdwRadius, 1.70);
    EXPECT_EQ(findElement(8)->symbol, "O");
    EXPECT_EQ(findElement("Xx"), nullptr);
    const Colour oxygen = findElement("O")->cpk;  // Jmol FF0D0D, linear
    EXPECT_DOUBLE_EQ(oxygen.x, 1.0);
    EXPECT_NEAR(oxygen.y, 0.004025, 1e-5);
}

TEST(MoleculeElements, AnAtomAloneIsItsVanDerWaalsSphere) {
    const MoleculeAtom atom{findElement("N"), {1, 2, 3}};
    const double T = 0.1;
    const BlobTerm term = atomTerm(atom, T);
    EXPECT_EQ(term.strength, 1);
    EXPECT_NEAR(term.sigma.x * std::sqrt(2 * std::log(1 / T)), 1.55, 1e-12);
    EXPECT_EQ(term.colour, findElement("N")->cpk);
}

TEST(MoleculeErrors, MalformedXyz) {
    auto xyz = [](const char* text) { return errorOf([&] { parseXyz(text, "m.xyz"); }); };
    EXPECT_EQ(xyz(""), "m.xyz:1:1: expected the number of atoms on the first line");
    EXPECT_EQ(xyz("three\n"), "m.xyz:1:1: expected the number of atoms, found 'three'");
    EXPECT_EQ(xyz("0\n\n"), "m.xyz:1:1: the file has no atoms");
    EXPECT_EQ(xyz("3\ncomment\nO 0 0 0\nH 1 0 0\n"), "m.xyz:5:1: expected atom 3 of 3 ('Element x y z'), found the end of the file");
    EXPECT_EQ(xyz("2\nc\nO 0 0 0\n\nH 1 0 0\n"), "m.xyz:4:1: expected atom 2 of 2 ('Element x y z'), found an empty line");
    EXPECT_EQ(xyz("1\nc\n  Qq 0 0 0\n"), "m.xyz:3:3: unknown element 'Qq'");
    EXPECT_EQ(xyz("1\nc\nO 0 zero 0\n"), "m.xyz:3:5: expected the y coordinate (a number), found 'zero'");
    EXPECT_EQ(xyz("1\nc\nO 0 0\n"), "m.xyz:3:6: expected the z coordinate after 'O'");
    EXPECT_EQ(xyz("1\nc\nO 0 0 nan\n"), "m.xyz:3:7: expected the z coordinate (a number), found 'nan'");
}

TEST(MoleculeErrors, MissingFile) {
    EXPECT_EQ(errorOf([] { loadMolecule("/nonexistent/x.xyz", "x.xyz"); }), "x.xyz:0:0: cannot open molecule file 'x.xyz'");
}

TEST(MoleculeScene, BlobFromFileColouredByElement) {
    const Scene scene = loadSceneText("Material { Id = 1; Diffuse = 0.2, 0.9, 0.2; }\n"
                                      "Blob { File = \"caffeine.xyz\"; Threshold = 0.05; Colour = ByElement; Material.Id = 1; }\n",
                                      "m.scene", molecules);
    ASSERT_EQ(scene.blobs.size(), 1u);
    const Blob& blob = scene.blobs[0];
    EXPECT_EQ(blob.terms.size(), 24u);
    EXPECT_TRUE(blob.byElement);
    // At an oxygen's centre its own red dominates.
    const SceneAccel accel(scene);
    const Colour c = accel.inner().blobs.shadingAt(blob, 0, {0.4700, 2.5688, 0.0006}, {0, 1, 0}, nullptr).diffuse;
    EXPECT_GT(c.x, 0.6);
    EXPECT_LT(c.z, 0.2);
}

TEST(MoleculeScene, FileErrorsNameTheMoleculeFile) {
    const std::string where = molecules + "nothing.xyz";
    EXPECT_EQ(errorOf([] { loadSceneText("Blob { File = \"nothing.xyz\"; Threshold = 0.1; }", "m.scene", "/nonexistent"); }),
              "/nonexistent/nothing.xyz:0:0: cannot open molecule file '/nonexistent/nothing.xyz'");
    EXPECT_EQ(errorOf([] { loadSceneText("Blob { File = \"water.xyz\"; Threshold = 1.5; }", "m.scene", molecules); }),
              "m.scene:1:40: 'Threshold' must be below 1 with 'File' (each atom has strength 1), found 1.5");
}

}  // namespace
}  // namespace raycast
