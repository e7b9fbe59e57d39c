// `raycast view` runs the viewer from a module loaded on demand (viewer/module_entry.cpp).
#pragma once

#include "viewer/viewer.h"

namespace raycast {

// Loads raycast-viewer.so from beside the running executable (the build tree) or from its
// installed place, and runs the viewer. Throws Error when the module cannot be loaded.
int runViewerModule(const ViewerOptions& options);

}  // namespace raycast
