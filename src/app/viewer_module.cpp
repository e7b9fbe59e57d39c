#include "app/viewer_module.h"

#include "app/module_loader.h"
#include "viewer/module_entry.h"

namespace raycast {

int runViewerModule(const ViewerOptions& options) {
    const auto entry = reinterpret_cast<ViewerEntry>(moduleEntry("raycast-viewer.so", viewerEntryName, "viewer"));
    return entry(&options);
}

}  // namespace raycast
