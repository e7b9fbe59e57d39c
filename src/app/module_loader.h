// The command's modules, loaded on demand (docs/speed.md, "Loading shared libraries"): the viewer
// (raycast-viewer.so, SDL2), the EXR codec (raycast-exr.so, OpenEXR) and the MPI schedulers
// (raycast-cluster.so, Open MPI). Each library they bring costs every process that links it its
// loading and relocation, whether it is used or not, so the command links none of them.
#pragma once

namespace raycast {

// The address of `entry` in the module `file` (say "raycast-exr.so"), loaded from beside the
// running executable (the build tree) or from its installed place (RAYCAST_MODULE_DIR_FROM_BIN,
// relative to the installed command). The module stays loaded until exit. Throws Error, naming
// `what` and the places looked at, when it cannot be loaded or lacks the entry.
void* moduleEntry(const char* file, const char* entry, const char* what);

}  // namespace raycast
