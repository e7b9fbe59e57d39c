// The one function the viewer module (module_entry.cpp) exports, and the name the command
// line looks it up by (app/viewer_module.cpp).
#pragma once

#include "viewer/viewer.h"

namespace raycast {
inline constexpr const char* viewerEntryName = "raycast_run_viewer";
using ViewerEntry = int (*)(const ViewerOptions*);
}  // namespace raycast

// runViewer(*options), with any error printed on stderr as `raycast` prints it; returns the exit status.
extern "C" int raycast_run_viewer(const raycast::ViewerOptions* options);
