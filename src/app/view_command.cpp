#include "app/view_command.h"
#include "app/threads_option.h"

#include <string>

#include <CLI/CLI.hpp>

#include "viewer/controls.h"

namespace raycast {

CLI::App* ViewCommand::addTo(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("view", "Open a scene in a window: orbit, fly, edit the file and watch it reload");
    cmd->add_option("scene", options.scene, "Scene file (the block format of docs/scene-format.md)")->required();
    cmd->add_option("-W,--width", options.width, "Window width in pixels (default Image.Width)")->check(CLI::Range(16, maxWindowSide));
    cmd->add_option("-H,--height", options.height, "Window height in pixels (default Image.Height)")
        ->check(CLI::Range(16, maxWindowSide));
    cmd->add_option("-s,--spp", options.samples,
                    "Samples per pixel of the still picture (default: Image.Samples, at least 8)")
        ->check(CLI::Range(1, 65536));
    addThreadsOption(*cmd, options.threads);
    cmd->add_option("--frames", options.frames,
                    "Render N refinement steps (fewer if the still is complete sooner), save --screenshot, exit")
        ->check(CLI::Range(1, 1 << 30));
    cmd->add_option("--screenshot", options.screenshot,
                    "PNG that --frames and the P key write (default for P: SCENE-view-N.png here)");
    cmd->add_option("--replay", options.replay, "Replay file of input events and checkpoints (docs/viewer.md)");
    cmd->add_option("--device", options.device,
                    "Where to render: auto (default: a hardware GPU when there is one, else the CPU), gpu "
                    "(OpenGL 4.5 compute shaders, the picture drawn without a copy back) or cpu")
        ->check(CLI::IsMember({"cpu", "gpu", "auto"}));
    cmd->add_flag("--stats", options.stats,
                  "Print the device, then the time to full resolution and to the still after each move");

    std::string controls = "Controls in the window:\n";
    for (std::string_view line : controlsHelp) controls += "  " + std::string(line) + "\n";
    cmd->footer(controls + "\nWithout a display, run it under a virtual one: xvfb-run -a raycast view ...");
    return cmd;
}

}  // namespace raycast
