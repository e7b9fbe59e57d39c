// Object File Format (Geomview's OFF), common in geometry processing: an optional header word
// OFF, COFF, NOFF or CNOFF (C: colours after each vertex, ignored; N: a normal after each
// vertex), the counts "vertices faces edges", the vertices, then one face per line as
// "n i0 ... i(n-1)" followed by optional colour values. '#' starts a comment. ASCII only.
#pragma once

#include <string>

#include "geometry/mesh_geometry.h"

namespace raycast {

MeshGeometry loadOff(const std::string& path);

}  // namespace raycast
