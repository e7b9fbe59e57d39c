// PDB and PDBx/mmCIF read by gemmi (load_structure.cpp), behind an interface of plain types that
// keeps gemmi to that one file (it alone is compiled as C++17, which it says why).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace raycast {

enum class MoleculeFormat { Xyz, Pdb, Mmcif };

struct StructureAtom {
    int           element;  // atomic number (1 for deuterium too)
    double        x, y, z;  // angstrom
    std::uint32_t chain;    // its chain's name, numbered in order of first appearance in the file
    std::uint32_t residue;  // its residue's name ("ALA", "HOH"), numbered the same way
    bool          water;    // gemmi's Residue::is_water (HOH, WAT, DOD, ...)
};

// Every atom of the first model of a PDB or mmCIF text (`format` not Xyz), every alternate
// location included. Throws Error at `file` and the line (and column) where known: gemmi's
// errors, coordinates that are not numbers, unknown elements and those `hasElement` rejects.
std::vector<StructureAtom> readStructure(std::string_view text, MoleculeFormat format, const std::string& file,
                                         bool (*hasElement)(int atomicNumber));

}  // namespace raycast
