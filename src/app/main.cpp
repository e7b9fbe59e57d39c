// The raycast command line: subcommands over the library; every error is printed once as
// `file:line:column: error: ...` and exits 1.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "app/render_command.h"
#include "app/view_command.h"
#include "core/error.h"

int main(int argc, char** argv) {
    CLI::App app{"raycast: a ray-casting renderer for scenes in the block format of the course notes"};
    app.footer(R"(Examples:
  raycast render scenes/notes-example.scene -o out.png      render the notes' example
  raycast render scene.scene --width 1920 --height 1080 --spp 16 -o big.png
  raycast render scene.scene --aov normal -o normals.png    debugging channels: normal, depth, id
  raycast view scenes/notes-example.scene                   explore it in a window; edit the file live
  raycast SUBCOMMAND --help                                 all options of a subcommand

Scene files: see docs/scene-format.md. Errors name file:line:column and exit with status 1.)");
    app.set_version_flag("--version", "raycast 0.1.0");
    app.require_subcommand(1);

    raycast::RenderCommand render;
    const CLI::App* renderApp = render.addTo(app);
    raycast::ViewCommand view;
    const CLI::App* viewApp = view.addTo(app);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (renderApp->parsed()) return render.run();
        if (viewApp->parsed()) return view.run();
    } catch (const raycast::Error& e) {
        fmt::print(stderr, "{}\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        fmt::print(stderr, "error: {}\n", e.what());
        return 1;
    }
    return 0;
}
