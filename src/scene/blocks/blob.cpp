// The Blob block (docs/scene-format.md, "Blob"; docs/implicit-surfaces.md): Gaussian terms from
// nested Atom blocks and/or a molecule file.
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "scene/block_checks.h"
#include "scene/load_molecule.h"
#include "scene/shape_block.h"

namespace raycast {
namespace {

BlobTerm readAtom(BlockReader&& r) {
    auto centre = r.vec3("Center");
    auto strength = r.number("Strength");
    auto sigma = r.scalarOrVec3("Sigma");
    r.finish();
    BlobTerm term{r.require(centre, "Center"), r.require(sigma, "Sigma"), strength.value_or(1.0)};
    if (!(term.sigma.x > 0 && term.sigma.y > 0 && term.sigma.z > 0))
        r.fail("Sigma", fmt::format("'Sigma' must be positive, found {}", formatVec(term.sigma)));
    if (term.strength == 0) r.fail("Strength", "'Strength' must not be zero");
    return term;
}

// The blob about to be added (the kind's next) follows the file's models from frame to frame.
// Its models must be as many as those of the scene's other trajectories: which count would
// number the frames is otherwise unclear.
void addTrajectory(ShapeBlock& block, const std::vector<BlobTerm>& terms, std::uint32_t firstAtom,
                   std::vector<std::vector<Vec3>> laterModels, const SourceLocation& where) {
    std::vector<BlobTrajectory>& trajectories = block.scene.trajectories;
    BlobTrajectory trajectory{static_cast<std::uint32_t>(block.scene.blobs.size()), terms, firstAtom,
                              std::move(laterModels), where};
    if (!trajectories.empty() && trajectories.front().models() != trajectory.models()) {
        const BlobTrajectory& first = trajectories.front();
        block.keys.fail("File", fmt::format("the file holds {} models, but the trajectory at {}:{}:{} holds {}: the "
                                            "trajectories of a scene must hold as many models",
                                            trajectory.models(), first.where.file, first.where.line,
                                            first.where.column, first.models()));
    }
    trajectories.push_back(std::move(trajectory));
}

}  // namespace

Blob readBlobBlock(ShapeBlock& block) {
    static constexpr std::string_view colourWords[] = {"ByElement", "ByChain", "ByResidue", "Material"};
    BlockReader& r = block.keys;
    auto threshold = r.number("Threshold");
    auto file = r.string("File");
    auto colour = r.word("Colour", colourWords);
    auto waters = r.boolean("Waters");
    auto hydrogens = r.boolean("Hydrogens");
    auto atoms = r.children("Atom");
    block.finish();
    const double T = r.require(threshold, "Threshold");
    checkPositive(r, "Threshold", T);
    const AtomColouring colouring = colour == "ByElement" ? AtomColouring::ByElement
                                    : colour == "ByChain" ? AtomColouring::ByChain
                                    : colour == "ByResidue" ? AtomColouring::ByResidue
                                                            : AtomColouring::Material;
    if (!file && (waters || hydrogens)) {
        const std::string_view key = waters ? "Waters" : "Hydrogens";
        r.fail(key, fmt::format("'{}' selects atoms of a 'File'; this Blob has none", key));
    }
    std::vector<BlobTerm> terms;
    for (const ast::Block* atom : atoms) terms.push_back(readAtom(BlockReader(*atom, block.sceneFile)));
    if (file) {
        if (!(T < 1)) r.fail("Threshold", fmt::format("'Threshold' must be below 1 with 'File' (each atom has strength 1), found {}", T));
        std::filesystem::path path(*file);
        if (path.is_relative()) path = std::filesystem::path(block.baseDir) / path;
        const MoleculeSelection selection{waters.value_or(true), hydrogens.value_or(true)};
        Molecule molecule = loadMolecule(path.string(), path.lexically_normal().string(), selection, block.memory);
        if (!molecule.hasResidues) {
            if (waters) r.fail("Waters", "'Waters' needs a file with residues (.pdb or .cif); an .xyz file has none");
            if (colouring == AtomColouring::ByChain || colouring == AtomColouring::ByResidue)
                r.fail("Colour", fmt::format("'Colour = {}' needs a file with chains and residues (.pdb or .cif); an "
                                             ".xyz file has none",
                                             *colour));
        }
        const auto firstAtom = static_cast<std::uint32_t>(terms.size());
        terms.reserve(terms.size() + molecule.atoms.size());
        for (const MoleculeAtom& atom : molecule.atoms) terms.push_back(atomTerm(atom, T, colouring));
        block.scene.inputs.push_back(path.string());
        if (!molecule.laterModels.empty())
            addTrajectory(block, terms, firstAtom, std::move(molecule.laterModels), r.locationOf("File"));
    }
    if (terms.empty()) r.failAtBlock("a Blob needs 'Atom' blocks or a 'File'");
    return makeBlob(terms, T, colouring != AtomColouring::Material);
}

}  // namespace raycast
