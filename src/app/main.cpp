// The raycast command line: subcommands over the library. Exit status, as POSIX tools have it
// (docs/limits.md, "Exit status"): 0 on success and for --help and --version; 2 for a command
// line CLI11 rejects (an unknown option, a bad or missing value), with its message and a pointer
// to --help; 1 for every error found while running, printed once as `file:line:column: error: ...`;
// 128 + the signal's number for an interrupted render (render_command.cpp).
#include <malloc.h>

#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "app/job.h"
#include "app/render_command.h"
#include "app/view_command.h"
#include "core/error.h"

namespace {

// A render is one short process that allocates and frees a few large buffers (the picture, the
// PNG encoder's bands and deflate states, each thread's tile buffers). glibc's defaults give
// each freed buffer back to the kernel at once (heap trimming, munmap, and MADV_DONTNEED in the
// worker threads' arenas) and grow the heap in small steps, so the next buffer costs system
// calls and its pages' first-touch faults again; on a virtual machine those calls were a tenth
// of the notes-style render's wall time under load (docs/speed.md, "the process's memory
// calls"). Here freed memory stays with the process for reuse up to a bound, and the heap grows
// in larger steps; buffers of 32 MiB and more are still mapped and unmapped on their own, so a
// large scene's peak resident set is what it was.
void keepFreedMemory() {
    constexpr int mib = 1 << 20;
    mallopt(M_MMAP_THRESHOLD, 32 * mib);
    mallopt(M_TRIM_THRESHOLD, 128 * mib);
    mallopt(M_TOP_PAD, 16 * mib);
}

}  // namespace

int main(int argc, char** argv) {
    keepFreedMemory();
    // Under mpirun every rank runs this same command line (docs/cluster.md). An error on one
    // rank ends the whole job, since the others would wait for it.
    std::unique_ptr<raycast::Job> job;
    try {
        job = std::make_unique<raycast::Job>();
    } catch (const raycast::Error& e) {
        fmt::print(stderr, "raycast: {}\n", e.what());
        return 1;
    }
    CLI::App app{"raycast: a ray-casting renderer for scenes in the block format of the course notes"};
    app.footer(R"(Examples:
  raycast render scenes/notes-example.scene -o out.png      render the notes' example
  raycast render scene.scene --width 1920 --height 1080 --spp 16 -o big.png
  raycast render scene.scene --aov normal -o normals.png    debugging channels: normal, depth, id
  raycast view scenes/notes-example.scene                   explore it in a window; edit the file live
  raycast SUBCOMMAND --help                                 all options of a subcommand

Scene files: see docs/scene-format.md. Errors name file:line:column. Exit status: 0 done,
1 an error in the scene, its files or the output, 2 a bad command line, 130 interrupted.)");
    app.set_version_flag("--version", "raycast 0.1.0");
    app.require_subcommand(1);

    raycast::RenderCommand render;
    const CLI::App* renderApp = render.addTo(app);
    raycast::ViewCommand view;
    const CLI::App* viewApp = view.addTo(app);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // CLI11 returns a code of its own per kind of usage error (105 for a value out of range,
        // 114 for an option given twice, ...): one status, 2, for all of them.
        constexpr int usageError = 2;
        return app.exit(e) == 0 ? 0 : usageError;
    }
    // On ranks other than 0 a message says which rank it comes from.
    const std::string rank = job->ranks() > 1 && !job->assembles() ? fmt::format("rank {}: ", job->rank()) : "";
    try {
        if (renderApp->parsed()) return render.run(*job);
        if (viewApp->parsed()) {
            if (job->ranks() > 1) throw raycast::Error("'raycast view' runs in one process, not under mpirun");
            return view.run();
        }
    } catch (const raycast::Error& e) {
        fmt::print(stderr, "{}{}\n", rank, e.what());
        return job->fail(1);
    } catch (const std::exception& e) {
        fmt::print(stderr, "{}error: {}\n", rank, e.what());
        return job->fail(1);
    }
    return 0;
}
