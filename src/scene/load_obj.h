// Wavefront OBJ, parsed on oneTBB's threads (load_obj.cpp): `v` positions, `vn` normals, `f`
// faces (polygons, with negative indices counted from the end). Materials,
// texture coordinates, lines and points are ignored. The file has smooth normals when every
// face corner names one; corners that pair one position with different normals become
// separate vertices.
#pragma once

#include <string>

#include "geometry/mesh_geometry.h"

namespace raycast {

MeshGeometry loadObj(const std::string& path);

}  // namespace raycast
