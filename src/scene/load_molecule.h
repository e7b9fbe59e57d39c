// Molecule files for `Blob { File = ...; }`: XYZ and PDB (ATOM and HETATM records), one
// Gaussian per atom with sigma from the element's van der Waals radius and its CPK colour.
// Malformed files throw Error at file:line:column.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/vec.h"
#include "geometry/blob.h"

namespace raycast {

struct Element {
    std::string_view symbol;     // "C", "Cl"
    int              number;     // atomic number Z
    double           vdwRadius;  // van der Waals radius, angstrom (Bondi 1964; Mantina et al. 2009)
    Colour           cpk;        // CPK colour (Jmol's table), linear RGB
};

// By symbol, any case ("CL", "cl", "Cl"); nullptr when unknown.
const Element* findElement(std::string_view symbol);
// By atomic number; nullptr when not in the table.
const Element* findElement(int number);

struct MoleculeAtom {
    const Element* element;
    Vec3           position;  // angstrom, as in the file
};

// Reads a .xyz or .pdb file (by extension, any case); `shownName` is the path for messages.
std::vector<MoleculeAtom> loadMolecule(const std::string& path, const std::string& shownName);

std::vector<MoleculeAtom> parseXyz(std::string_view text, const std::string& fileName);
std::vector<MoleculeAtom> parsePdb(std::string_view text, const std::string& fileName);

// The blob term of an atom at threshold T: strength 1 and sigma = r_vdW / sqrt(2 ln(1 / T)),
// so that the atom alone is a sphere of its van der Waals radius (T must be below 1).
BlobTerm atomTerm(const MoleculeAtom& atom, double threshold);

}  // namespace raycast
