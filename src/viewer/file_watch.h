// Change detection for hot reload: the scene file and every file it names (meshes, molecules)
// are polled for their modification time, size and inode (POSIX stat).
//
// Polling rather than inotify: editors save by writing a new file and renaming it over the old
// one, which an inotify watch on the old inode misses; a path polled by name sees it, on any
// file system, and a few stat calls every tenth of a second cost nothing next to a frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace raycast {

class FileWatch {
public:
    // Replaces the watched list and records each file's current state (a missing file is a state
    // too: its appearance is a change).
    void watch(std::vector<std::string> paths);

    // True, once, when any watched file differs from its recorded state; records the new state.
    bool changed();

    const std::vector<std::string>& paths() const { return paths_; }

private:
    // The inode too: a save by rename within one tick of the kernel's file clock (a few ms)
    // leaves time and perhaps size alike, but the file is a new one.
    struct State {
        bool exists = false;
        std::int64_t modified = 0;  // nanoseconds since the epoch
        std::int64_t size = 0;
        std::uint64_t inode = 0;
        bool operator==(const State&) const = default;
    };
    static State stateOf(const std::string& path);

    std::vector<std::string> paths_;
    std::vector<State> states_;
};

}  // namespace raycast
