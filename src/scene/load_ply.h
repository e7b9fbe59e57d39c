// Stanford PLY in ASCII and in binary little- and big-endian: the `vertex` element's x, y, z
// (and nx, ny, nz when all three are given), the `face` element's vertex_indices (or
// vertex_index) list; every other element and property is read past and ignored.
//
// Hand-written because Debian 12 packages no PLY reader for C++ (tinyply, happly, miniply and
// rply are not in it), and a reader is small: what needs care is validation, which gives ASCII
// errors a line number and binary ones a byte offset.
#pragma once

#include <string>

#include "geometry/mesh_geometry.h"

namespace raycast {

MeshGeometry loadPly(const std::string& path);

}  // namespace raycast
