// The PDBx/mmCIF molecule reader (gemmi through scene/load_molecule.h) on arbitrary text, then
// the blob of its atoms.
#include "fuzz_molecule.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return raycast::fuzz::fuzzMolecule(data, size, [](const std::string& text) {
        return raycast::parseStructure(text, raycast::MoleculeFormat::Mmcif, "fuzz.cif").atoms;
    });
}
