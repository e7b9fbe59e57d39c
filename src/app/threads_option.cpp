#include "app/threads_option.h"

#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "render/tbb_tile_scheduler.h"

namespace raycast {

CLI::Option* addThreadsOption(CLI::App& command, int& threads) {
    return command.add_option("-t,--threads", threads, "Worker threads (default 0: every core)")
        ->check(CLI::Range(0, 1024))
        ->each([](const std::string& value) {
            const int cores = availableThreads();
            if (std::stoi(value) > cores)
                fmt::print(stderr, "raycast: --threads {}: this process may use {} core{}, so it renders with {}\n", value,
                           cores, cores == 1 ? "" : "s", cores);
        });
}

}  // namespace raycast
