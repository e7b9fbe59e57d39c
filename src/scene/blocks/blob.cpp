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

}  // namespace

Blob readBlobBlock(ShapeBlock& block) {
    static constexpr std::string_view colourWords[] = {"ByElement", "Material"};
    BlockReader& r = block.keys;
    auto threshold = r.number("Threshold");
    auto file = r.string("File");
    auto colour = r.word("Colour", colourWords);
    auto atoms = r.children("Atom");
    block.finish();
    const double T = r.require(threshold, "Threshold");
    checkPositive(r, "Threshold", T);
    std::vector<BlobTerm> terms;
    for (const ast::Block* atom : atoms) terms.push_back(readAtom(BlockReader(*atom, block.sceneFile)));
    if (file) {
        if (!(T < 1)) r.fail("Threshold", fmt::format("'Threshold' must be below 1 with 'File' (each atom has strength 1), found {}", T));
        std::filesystem::path path(*file);
        if (path.is_relative()) path = std::filesystem::path(block.baseDir) / path;
        for (const MoleculeAtom& atom : loadMolecule(path.string(), path.lexically_normal().string()))
            terms.push_back(atomTerm(atom, T));
        block.scene.inputs.push_back(path.string());
    }
    if (terms.empty()) r.failAtBlock("a Blob needs 'Atom' blocks or a 'File'");
    return makeBlob(terms, T, colour == "ByElement");
}

}  // namespace raycast
