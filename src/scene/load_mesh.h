// Reading mesh files into MeshGeometry, chosen by extension: .obj (load_obj.h), .ply
// (load_ply.h), .off (load_off.h). Every failure is an Error naming the file and the line, or
// for binary data the byte offset: unreadable files, malformed numbers, missing or out-of-range
// indices, faces of fewer than three vertices, truncated data, NaN or infinite coordinates.
// Polygons are split into triangle fans.
#pragma once

#include <string>

#include "geometry/mesh_geometry.h"

namespace raycast {

MeshGeometry loadMeshFile(const std::string& path);

}  // namespace raycast
