// PDB and PDBx/mmCIF through gemmi (scene/load_structure.cpp): the shipped protein gives one
// picture from its PDB, mmCIF and gzipped files; selections remove exactly the atoms they name;
// chains and residue names are numbered for VMD's palette; a generated structure of over
// 100,000 atoms (more than PDB can hold) loads; gemmi's errors name the file and line.
#include <gtest/gtest.h>

#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "error_of.h"
#include "image/srgb.h"
#include "render/renderer.h"
#include "scene/load_molecule.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

const std::string molecules = std::string(RAYCAST_SOURCE_DIR) + "/scenes/molecules/";

std::string readGzip(const std::string& path) {  // plain files read as they are
    const std::unique_ptr<gzFile_s, int (*)(gzFile)> in(gzopen(path.c_str(), "rb"), &gzclose);
    std::string text;
    char buffer[1 << 16];
    for (int n; (n = gzread(in.get(), buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
    return text;
}

void writeFile(const fs::path& path, const std::string& text, bool gzip) {
    if (!gzip) {
        std::ofstream(path, std::ios::binary) << text;
        return;
    }
    const std::unique_ptr<gzFile_s, int (*)(gzFile)> out(gzopen(path.c_str(), "wb1"), &gzclose);
    ASSERT_EQ(gzwrite(out.get(), text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
}

class StructureFiles : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(testing::TempDir()) / fmt::format("raycast-structure-{}-{}", getpid(),
                                                          testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path dir_;
};

// scenes/enterotoxin.scene with another file for its blob, at 80 x 60: its floats.
Image renderProtein(const std::string& file) {
    std::ifstream in(std::string(RAYCAST_SOURCE_DIR) + "/scenes/enterotoxin.scene");
    std::string text(std::istreambuf_iterator<char>(in), {});
    const std::string shipped = "molecules/1tii.cif.gz";
    text.replace(text.find(shipped), shipped.size(), file);
    Scene scene = loadSceneText(text, "enterotoxin.scene");
    scene.image.width = 80;
    scene.image.height = 60;
    const SceneAccel accel(scene);
    return render(accel);
}

TEST_F(StructureFiles, TheProteinGivesOnePictureFromPdbMmcifAndGzip) {
    // Shipped: the PDB file and the mmCIF file gemmi wrote from it, gzipped; made here: the plain
    // mmCIF and the gzipped PDB.
    const fs::path cif = dir_ / "1tii.cif", pdbGz = dir_ / "1tii.pdb.gz";
    writeFile(cif, readGzip(molecules + "1tii.cif.gz"), false);
    writeFile(pdbGz, readGzip(molecules + "1tii.pdb"), true);
    const Image fromPdb = renderProtein(molecules + "1tii.pdb");
    std::size_t covered = 0;
    for (float v : fromPdb.rgb) covered += v > 0;
    EXPECT_GT(covered, fromPdb.rgb.size() / 10) << "the protein fills part of the picture";
    for (const std::string& other : {molecules + "1tii.cif.gz", cif.string(), pdbGz.string()})
        EXPECT_TRUE(renderProtein(other).rgb == fromPdb.rgb) << other;
}

TEST_F(StructureFiles, ChainsAndResidueNamesInOrderOfFirstAppearance) {
    const Molecule protein = loadMolecule(molecules + "1tii.pdb", "1tii.pdb");
    ASSERT_EQ(protein.atoms.size(), 5684u);
    EXPECT_TRUE(protein.hasResidues);
    // COMPND: chains D, E, F, G, H, A, C, in that order in the file; the waters follow with a
    // blank chain name, an eighth.
    std::uint32_t chains = 0, residues = 0;
    for (const MoleculeAtom& a : protein.atoms) {
        chains = std::max(chains, a.chain + 1);
        residues = std::max(residues, a.residue + 1);
    }
    EXPECT_EQ(chains, 8u);
    EXPECT_EQ(protein.atoms.front().chain, 0u);  // GLY D1
    EXPECT_EQ(protein.atoms.front().residue, 0u);
    EXPECT_EQ(protein.atoms.back().residue, residues - 1);  // the last water: HOH came last
    EXPECT_TRUE(protein.atoms.back().water);
    // VMD's first colours: blue, red, gray (0.35, decoded from sRGB).
    EXPECT_EQ(vmdColour(0), (Colour{0, 0, 1}));
    EXPECT_EQ(vmdColour(1), (Colour{1, 0, 0}));
    EXPECT_DOUBLE_EQ(vmdColour(2).x, linearFromSrgb(0.35));
    EXPECT_EQ(vmdColour(33), vmdColour(1));
    const BlobTerm term = atomTerm(protein.atoms.front(), 0.1, AtomColouring::ByChain);
    EXPECT_EQ(term.colour, vmdColour(0));
}

// A chain of residues with waters, hydrogens and a deuterium; each selection leaves exactly
// the atoms it does not name, in file order.
TEST_F(StructureFiles, SelectionsRemoveExactlyTheAtomsTheyName) {
    const std::string text =
        "ATOM      1  N   GLY A   1       1.000   0.000   0.000  1.00  0.00           N\n"
        "ATOM      2  CA  GLY A   1       2.000   0.000   0.000  1.00  0.00           C\n"
        "ATOM      3  H   GLY A   1       3.000   0.000   0.000  1.00  0.00           H\n"
        "ATOM      4  D2  GLY A   1       4.000   0.000   0.000  1.00  0.00           D\n"
        "TER       5      GLY A   1\n"
        "HETATM    6  O   HOH A 101       5.000   0.000   0.000  1.00  0.00           O\n"
        "HETATM    7  H1  HOH A 101       6.000   0.000   0.000  1.00  0.00           H\n"
        "HETATM    8  H2  HOH A 101       7.000   0.000   0.000  1.00  0.00           H\n"
        "HETATM    9  O   WAT B 102       8.000   0.000   0.000  1.00  0.00           O\n"
        "HETATM   10  C1  EOH B 103       9.000   0.000   0.000  1.00  0.00           C\n"
        "HETATM   11  H1  EOH B 103      10.000   0.000   0.000  1.00  0.00           H\n"
        "END\n";
    const fs::path file = dir_ / "selection.pdb";
    writeFile(file, text, false);
    auto kept = [&](MoleculeSelection selection) {
        std::vector<double> xs;
        for (const MoleculeAtom& a : loadMolecule(file.string(), "selection.pdb", selection).atoms) xs.push_back(a.position.x);
        return xs;
    };
    EXPECT_EQ(kept({}), (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
    EXPECT_EQ(kept({.waters = false}), (std::vector<double>{1, 2, 3, 4, 9, 10}));
    EXPECT_EQ(kept({.hydrogens = false}), (std::vector<double>{1, 2, 5, 8, 9}));
    EXPECT_EQ(kept({.waters = false, .hydrogens = false}), (std::vector<double>{1, 2, 9}));

    // On the protein: 215 HOH records, no hydrogens.
    const auto count = [&](MoleculeSelection s) { return loadMolecule(molecules + "1tii.pdb", "1tii.pdb", s).atoms.size(); };
    EXPECT_EQ(count({.waters = false}), 5684u - 215u);
    EXPECT_EQ(count({.hydrogens = false}), 5684u);
}

TEST_F(StructureFiles, SceneKeys) {
    const std::string base = "Camera { Position = 0, 0, -40; }\n";
    auto scene = [&](const std::string& blob) { return errorOf([&] { loadSceneText(base + blob, "s.scene", molecules); }); };
    EXPECT_EQ(scene("Blob { File = \"glycine.pdb\"; Threshold = 0.1; Colour = ByResidue; Hydrogens = false; }"), "no error");
    EXPECT_EQ(scene("Blob { File = \"water.xyz\"; Threshold = 0.1; Waters = false; }"),
              "s.scene:2:54: 'Waters' needs a file with residues (.pdb or .cif); an .xyz file has none");
    EXPECT_EQ(scene("Blob { File = \"water.xyz\"; Threshold = 0.1; Colour = ByChain; }"),
              "s.scene:2:54: 'Colour = ByChain' needs a file with chains and residues (.pdb or .cif); an .xyz file has none");
    EXPECT_EQ(scene("Blob { Threshold = 0.1; Hydrogens = false; Atom { Center = 0, 0, 0; Sigma = 1; } }"),
              "s.scene:2:37: 'Hydrogens' selects atoms of a 'File'; this Blob has none");
    EXPECT_EQ(scene("Blob { File = \"water.xyz\"; Threshold = 0.1; Hydrogens = false; Waters = true; }"),
              "s.scene:2:73: 'Waters' needs a file with residues (.pdb or .cif); an .xyz file has none");
    const Scene hydrogenFree =
        loadSceneText(base + "Blob { File = \"glycine.pdb\"; Threshold = 0.1; Hydrogens = false; }", "s.scene", molecules);
    EXPECT_EQ(hydrogenFree.blobs[0].terms.size(), 5u);  // N, CA, C, O, OXT
}

// More atoms than a PDB file can number: an mmCIF file of 100,008 carbon atoms in residues of
// eight, chains of 1,000 residues.
TEST_F(StructureFiles, AnMmcifOfOverAHundredThousandAtomsLoads) {
    constexpr int atoms = 100'008;
    std::string text =
        "data_big\nloop_\n_atom_site.group_PDB\n_atom_site.id\n_atom_site.type_symbol\n_atom_site.label_atom_id\n"
        "_atom_site.label_alt_id\n_atom_site.label_comp_id\n_atom_site.label_asym_id\n_atom_site.label_seq_id\n"
        "_atom_site.Cartn_x\n_atom_site.Cartn_y\n_atom_site.Cartn_z\n_atom_site.occupancy\n_atom_site.B_iso_or_equiv\n"
        "_atom_site.auth_seq_id\n_atom_site.auth_asym_id\n_atom_site.pdbx_PDB_model_num\n";
    for (int i = 0; i < atoms; ++i) {
        const int residue = i / 8, chain = residue / 1000;
        text += fmt::format("HETATM {} C C{} . LIG C{} {} {:.3f} {:.3f} {:.3f} 1 20 {} C{} 1\n", i + 1, i % 8, chain,
                            residue + 1, 1.5 * (i % 47), 1.5 * (i / 47 % 47), 1.5 * (i / (47 * 47)), residue + 1, chain);
    }
    const fs::path file = dir_ / "big.cif.gz";
    writeFile(file, text, true);
    const Molecule molecule = loadMolecule(file.string(), "big.cif.gz");
    ASSERT_EQ(molecule.atoms.size(), static_cast<std::size_t>(atoms));
    const MoleculeAtom& last = molecule.atoms.back();
    EXPECT_EQ(last.position.x, 1.5 * ((atoms - 1) % 47));
    EXPECT_EQ(last.position.z, 1.5 * ((atoms - 1) / (47 * 47)));
    EXPECT_EQ(last.chain, static_cast<std::uint32_t>((atoms - 1) / 8 / 1000));
    const Scene scene = loadSceneText("Blob { File = \"big.cif.gz\"; Threshold = 0.1; Colour = ByChain; }", "big.scene", dir_.string());
    EXPECT_EQ(scene.blobs[0].terms.size(), static_cast<std::size_t>(atoms));
}

TEST(StructureErrors, GemmiErrorsNameTheFileAndLine) {
    auto pdb = [](const std::string& text) { return errorOf([&] { parseStructure(text, MoleculeFormat::Pdb, "m.pdb"); }); };
    auto cif = [](const std::string& text) { return errorOf([&] { parseStructure(text, MoleculeFormat::Mmcif, "m.cif"); }); };
    EXPECT_EQ(pdb("HEADER x\nEND\n"), "m.pdb:0:0: the file has no atoms (no ATOM or HETATM records, or no _atom_site loop)");
    EXPECT_EQ(pdb("REMARK\nATOM      1  N   GLY A   1       1.000   2.000\n"), "m.pdb:2:1: The line is too short to be correct:");
    EXPECT_EQ(pdb("ATOM      1  N   GLY A   1       1.000   2.0x0   3.000  1.00  0.00\n"),
              "m.pdb:1:39: expected the y coordinate (a number in columns 39-46), found '2.0x0'");
    EXPECT_EQ(pdb("ATOM      1  N   GLY A   1       1.000   2.000     nan  1.00  0.00\n"),
              "m.pdb:1:47: expected the z coordinate (a number in columns 47-54), found 'nan'");
    EXPECT_EQ(pdb("REMARK\nATOM      7  N   GLY A   1       1.000   2.000   3.000  1.00  0.00          Qq\n"),
              "m.pdb:2:77: atom 7 ('N' of GLY A1): unknown element");
    EXPECT_EQ(pdb(std::string("REMARK x\nLINK  ab\0cd\n", 20)), "m.pdb:2:9: a NUL byte, which a PDB file (text) cannot hold");
    // A LINK record of 75 columns (gemmi would read its distance past the end) reads.
    EXPECT_EQ(pdb("ATOM      1  N   GLY A   1       1.000   2.000   3.000  1.00  0.00           N\n"
                  "LINK         N   GLY A   1                 N   GLY A   1     1555   1555  2.\n"),
              "no error");
    EXPECT_EQ(cif("data_x\nloop_\n_atom_site.id\n_atom_site.type_symbol\n'unterminated\n"), "m.cif:5:14: unterminated 'string'");
    EXPECT_EQ(cif("not a cif\n"), "m.cif:1:1: expected block header (data_)");
    const std::string loop =
        "data_x\nloop_\n_atom_site.group_PDB\n_atom_site.id\n_atom_site.type_symbol\n_atom_site.label_atom_id\n"
        "_atom_site.label_alt_id\n_atom_site.label_comp_id\n_atom_site.label_asym_id\n_atom_site.Cartn_x\n"
        "_atom_site.Cartn_y\n_atom_site.Cartn_z\n_atom_site.occupancy\n_atom_site.B_iso_or_equiv\n_atom_site.auth_seq_id\n";
    EXPECT_EQ(cif(loop + "ATOM 1 C CA . GLY A 1.0 2.0 3.0 1 20 1\n"), "no error");
    EXPECT_EQ(cif(loop + "ATOM 1 C CA . GLY A 1.0 two 3.0 1 20 1\n"), "m.cif:0:0: atom 1 ('CA' of GLY A1): its coordinates are not all numbers");
    EXPECT_EQ(cif(loop + "ATOM 1 Qq CA . GLY A 1.0 2.0 3.0 1 20 1\n"), "m.cif:0:0: atom 1 ('CA' of GLY A1): unknown element");
    EXPECT_EQ(cif(loop + "ATOM 1 C CA . GLY A 1.0 2.0 3.0 1 20\n"), "m.cif:2:1: Wrong number of values in the loop");
    EXPECT_EQ(cif(loop + "ATOM 1 C CA . GLY A 1.0 2.0 3.0 1 20 1\nATOM 2 C CB . GLY A 1.0 2.0 3.0 1 20 -99999999999\n"),
              "m.cif:2:1: row 2 of _atom_site: auth_seq_id '-99999999999' is an integer too large");
    // Other categories are not read: one gemmi would stop on changes nothing.
    EXPECT_EQ(cif(loop + "ATOM 1 C CA . GLY A 1.0 2.0 3.0 1 20 1\n_entity_poly_seq.num 99999999999\n"), "no error");
}

// Records from files that are not the current wwPDB format, as PyMOL's tutorial and test files
// hold them (scene/load_structure.cpp, repairRecords): each reads as the element PyMOL shows.
TEST(StructureRecords, LegacyAndSimulationRecordsGiveTheirElements) {
    struct Case {
        const char* record;
        std::string_view element;
    } cases[] = {
        // Before 1996: the entry id and a line number in columns 73-80, where element and charge are now.
        {"ATOM      1  N   PRO A   1      13.120  39.003   5.159  1.00 55.41      1HPV 186", "N"},
        {"HETATM 1701 AC5  AP5 A 215      11.690  47.264  21.916  1.00 19.01      1AKE1855", "C"},
        // AMBER: every name written from column 13, no element columns.
        {"ATOM      2 CH3  ACE     1      -3.811  -0.502   0.471  1.00  0.00", "C"},
        {"ATOM     33 NH1  ARG     3       1.000   2.000   3.000  1.00  0.00", "N"},
        {"ATOM      1 HH31 ACE     1      -4.164   0.462   0.807  1.00  0.00", "H"},
        // What the name says where it is an element with a radius, and what the columns say.
        {"HETATM    1 CA    CA A   1       1.000   2.000   3.000  1.00  0.00", "Ca"},
        {"ATOM      1  CA  GLY A   1       1.000   2.000   3.000  1.00  0.00", "C"},
        {"ATOM      1  CA  GLY A   1       1.000   2.000   3.000  1.00  0.00           C1-", "C"},
        {"ATOM      1  CA  GLY A   1       1.000   2.000   3.000  1.00  0.00          SE", "Se"},
    };
    for (const Case& c : cases) {
        const Molecule molecule = parseStructure(std::string(c.record) + "\n", MoleculeFormat::Pdb, "m.pdb");
        ASSERT_EQ(molecule.atoms.size(), 1u) << c.record;
        EXPECT_EQ(molecule.atoms[0].element->symbol, c.element) << c.record;
        EXPECT_EQ(molecule.atoms[0].position, (Vec3{std::stod(std::string(c.record).substr(30, 8)),
                                                    std::stod(std::string(c.record).substr(38, 8)),
                                                    std::stod(std::string(c.record).substr(46, 8))})) << c.record;
    }
}

TEST(StructureErrors, FileTypesAndBrokenGzip) {
    EXPECT_EQ(errorOf([] { loadMolecule("x.mol2", "x.mol2"); }),
              "x.mol2:0:0: unknown molecule file type '.mol2' (expected .xyz, .pdb, .ent, .cif or .mmcif, each optionally .gz)");
    EXPECT_EQ(moleculeFormat("a/B.CIF.GZ", "b"), MoleculeFormat::Mmcif);
    EXPECT_EQ(moleculeFormat("a.ent", "a"), MoleculeFormat::Pdb);
    // The first half of a gzipped file: an error, not a structure cut short.
    const fs::path dir = fs::path(testing::TempDir()) / fmt::format("raycast-gz-{}", getpid());
    fs::create_directories(dir);
    std::string whole;
    {
        std::ifstream in(molecules + "1tii.cif.gz", std::ios::binary);
        whole.assign(std::istreambuf_iterator<char>(in), {});
    }
    writeFile(dir / "cut.cif.gz", whole.substr(0, whole.size() / 2), false);
    EXPECT_EQ(errorOf([&] { loadMolecule((dir / "cut.cif.gz").string(), "cut.cif.gz"); }),
              "cut.cif.gz:0:0: cannot read molecule file 'cut.cif.gz': unexpected end of file");
    fs::remove_all(dir);
}

}  // namespace
}  // namespace raycast
