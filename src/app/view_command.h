// `raycast view`: the interactive viewer (viewer/viewer.h) behind a subcommand.
#pragma once

#include "app/viewer_module.h"
#include "viewer/viewer.h"

namespace CLI {
class App;
}

namespace raycast {

struct ViewCommand {
    ViewerOptions options;

    CLI::App* addTo(CLI::App& app);  // registers the subcommand and its options
    int run() const { return runViewerModule(options); }  // throws Error
};

}  // namespace raycast
