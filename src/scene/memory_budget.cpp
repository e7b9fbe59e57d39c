#include "scene/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include <fmt/core.h>

namespace raycast {
namespace {

// The number after `key` in a file of `key value` lines (/proc/meminfo), 0 when absent.
std::uint64_t fieldOf(const char* path, std::string_view key) {
    std::ifstream in(path);
    std::string name;
    std::uint64_t value = 0;
    while (in >> name >> value) {
        if (name == key) return value;
        in.ignore(1 << 10, '\n');
    }
    return 0;
}

// A cgroup v2 file holding one number or "max" (no limit: 0 here).
std::uint64_t cgroupValue(const char* path) {
    std::ifstream in(path);
    std::uint64_t value = 0;
    return in >> value ? value : 0;
}

}  // namespace

MemoryBudget MemoryBudget::ofMachine() { return MemoryBudget(availableMemory()); }

bool MemoryBudget::reserve(std::uint64_t bytes) {
    if (!fits(bytes)) return false;
    estimate_ += bytes;
    return true;
}

std::string MemoryBudget::refusal(std::string_view what, std::uint64_t needed) const {
    // Figures that round alike are given in bytes, so the message never reads "5.0 MiB, more than 5.0 MiB".
    const bool close = formatBytes(needed) == formatBytes(bound_);
    const auto shown = [close](std::uint64_t bytes) { return close ? fmt::format("{} bytes", bytes) : formatBytes(bytes); };
    const std::string bound = fmt::format("{} {}", shown(bound_),
                                          fromOption_ ? "that --max-memory allows" : "available (--max-memory sets the bound)");
    if (needed == 0) return fmt::format("{} needs more memory than the {}", what, bound);
    return fmt::format("{} needs about {} of memory, more than the {}", what, shown(needed), bound);
}

std::uint64_t availableMemory() {
    std::uint64_t available = fieldOf("/proc/meminfo", "MemAvailable:") * 1024;
    if (available == 0)
        available = static_cast<std::uint64_t>(sysconf(_SC_PHYS_PAGES)) * static_cast<std::uint64_t>(sysconf(_SC_PAGE_SIZE));
    if (std::uint64_t limit = cgroupValue("/sys/fs/cgroup/memory.max"); limit > 0) {
        const std::uint64_t used = cgroupValue("/sys/fs/cgroup/memory.current");
        available = std::min(available, limit > used ? limit - used : 0);
    }
    if (rlimit rl{}; getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
        available = std::min<std::uint64_t>(available, rl.rlim_cur);
    return available;
}

std::string formatBytes(std::uint64_t bytes) {
    static constexpr const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    if (bytes < 1024) return fmt::format("{} B", bytes);
    double value = static_cast<double>(bytes) / 1024;
    std::size_t unit = 0;
    while (value >= 1024 && unit + 1 < std::size(units)) {
        value /= 1024;
        ++unit;
    }
    return fmt::format("{:.1f} {}", value, units[unit]);
}

}  // namespace raycast
