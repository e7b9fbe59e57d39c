// The PDB molecule reader (scene/load_molecule.h) on arbitrary text, then the blob of its atoms.
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "geometry/blob.h"
#include "scene/load_molecule.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace raycast;
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::vector<MoleculeAtom> atoms;
    try {
        atoms = parsePdb(text, "fuzz.pdb");
    } catch (const Error&) {
        return 0;
    }
    if (atoms.empty()) return 0;
    std::vector<BlobTerm> terms;
    for (const MoleculeAtom& atom : atoms) terms.push_back(atomTerm(atom, 0.5));
    const Blob blob = makeBlob(terms, 0.5, true);
    SurfaceHit hit;
    intersect(blob, Ray{atoms[0].position - Vec3{0, 0, 10}, Vec3{0, 0, 1}}, 0.0, 1e30, hit);
    return 0;
}
