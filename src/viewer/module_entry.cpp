// The viewer as a loadable module (raycast-viewer.so): `raycast view` dlopens it, so that the
// `raycast` command itself links no window system. SDL2 pulls in about 50 shared libraries
// (X11, Wayland, PulseAudio, ...), whose loading would slow every `raycast render` (docs/viewer.md,
// "A module loaded on demand").
#include <cstdio>
#include <exception>

#include <fmt/core.h>

#include "core/error.h"
#include "viewer/module_entry.h"
#include "viewer/viewer.h"

extern "C" int raycast_run_viewer(const raycast::ViewerOptions* options) {
    // Errors are printed here, as main() prints them, rather than thrown across the module's
    // boundary: the module holds its own copy of the library and of its exception types.
    try {
        return raycast::runViewer(*options);
    } catch (const raycast::Error& e) {
        fmt::print(stderr, "{}\n", e.what());
    } catch (const std::exception& e) {
        fmt::print(stderr, "error: {}\n", e.what());
    }
    return 1;
}
