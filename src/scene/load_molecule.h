// Molecule files for `Blob { File = ...; }`: XYZ, PDB and PDBx/mmCIF, each plain or gzipped; one
// Gaussian per atom with sigma from the element's van der Waals radius, coloured by element, by
// chain or by residue name. PDB and mmCIF are read by gemmi (load_structure.cpp); XYZ, which
// gemmi does not read (Open Babel does, a large GPL library for a format this small), by
// parseXyz here. Malformed files throw Error naming the file and, where the reader knows it,
// the line and column.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec.h"
#include "geometry/blob.h"
#include "scene/memory_budget.h"
#include "scene/read_structure.h"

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
    Vec3           position;     // angstrom, as in the file
    std::uint32_t  chain   = 0;  // its chain's name, numbered in order of first appearance in the file (0 for XYZ)
    std::uint32_t  residue = 0;  // its residue's name ("ALA", "HOH"), numbered the same way (0 for XYZ)
    bool           water   = false;  // in a water residue (gemmi's Residue::is_water: HOH, WAT, DOD, ...)
};

struct Molecule {
    std::vector<MoleculeAtom> atoms;  // of the first model (frame)
    bool hasResidues = false;  // chains, residue names and waters are known (PDB, mmCIF; not XYZ)
    // A trajectory's models after the first (the further frames of an .xyz, MODELs of a PDB,
    // models of an mmCIF file): each the positions of `atoms` in that model, in their order.
    // Elements, chains and residues are the first model's, as VMD reads a trajectory's frames.
    // Empty for a file of one model.
    std::vector<std::vector<Vec3>> laterModels;
};

// Which atoms of a file become terms; the defaults keep them all.
struct MoleculeSelection {
    bool waters    = true;  // atoms of water residues
    bool hydrogens = true;  // hydrogen and deuterium atoms
};

// The format for a path's extension, any case, after a ".gz" is taken off: .xyz; .pdb or .ent;
// .cif or .mmcif. Throws Error at `shownName` for any other.
MoleculeFormat moleculeFormat(const std::string& path, const std::string& shownName);

// Reads the file (gzipped when it starts with gzip's signature, whatever its name) and keeps the
// atoms that `selection` keeps, in every model; `shownName` is the path for messages. The
// file's text must fit in what `memory` has left, and the atoms' estimate (estimatedAtomBytes
// each, scene/limits.h, and a position per later model) joins it; without it the bound is the
// memory the machine has available.
Molecule loadMolecule(const std::string& path, const std::string& shownName, const MoleculeSelection& selection,
                      MemoryBudget& memory);
Molecule loadMolecule(const std::string& path, const std::string& shownName, const MoleculeSelection& selection = {});

// Text already in memory (uncompressed), every atom of every model. A later model holding
// another number of atoms than the first is an error at its first line.
Molecule parseMolecule(std::string_view text, MoleculeFormat format, const std::string& fileName);
Molecule parseXyz(std::string_view text, const std::string& fileName);
// readStructure's atoms (scene/read_structure.h) as MoleculeAtoms.
Molecule parseStructure(std::string_view text, MoleculeFormat format, const std::string& fileName);

// How a Blob's file atoms are coloured (`Colour = ...`); Material: not at all.
enum class AtomColouring { Material, ByElement, ByChain, ByResidue };

// VMD's colour table (ids 0 to 31: blue, red, gray, orange, yellow, tan, silver, green, white,
// pink, cyan, purple, lime, mauve, ochre, iceblue, black, ...), linear RGB; `index` is taken
// mod 32, as VMD colours the k-th chain or residue name it meets (molecule_palette.cpp).
Colour vmdColour(std::uint32_t index);

// The blob term of an atom at threshold T: strength 1 and sigma = r_vdW / sqrt(2 ln(1 / T)),
// so that the atom alone is a sphere of its van der Waals radius (T must be below 1); its
// colour as `colouring` says (none for Material).
BlobTerm atomTerm(const MoleculeAtom& atom, double threshold, AtomColouring colouring = AtomColouring::ByElement);

}  // namespace raycast
