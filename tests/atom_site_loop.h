// The head of an mmCIF _atom_site loop with the columns gemmi needs to build a structure, for
// tests that write mmCIF files: each row then gives group, id, element, atom name, alternate
// location, residue name, chain, residue number, x, y, z, occupancy, B, author residue number,
// author chain and model number.
#pragma once

namespace raycast {

inline constexpr const char* atomSiteLoop =
    "loop_\n_atom_site.group_PDB\n_atom_site.id\n_atom_site.type_symbol\n_atom_site.label_atom_id\n"
    "_atom_site.label_alt_id\n_atom_site.label_comp_id\n_atom_site.label_asym_id\n_atom_site.label_seq_id\n"
    "_atom_site.Cartn_x\n_atom_site.Cartn_y\n_atom_site.Cartn_z\n_atom_site.occupancy\n_atom_site.B_iso_or_equiv\n"
    "_atom_site.auth_seq_id\n_atom_site.auth_asym_id\n_atom_site.pdbx_PDB_model_num\n";

}  // namespace raycast
