#include "viewer/file_watch.h"

#include <chrono>
#include <filesystem>

namespace raycast {

void FileWatch::watch(std::vector<std::string> paths) {
    paths_ = std::move(paths);
    states_.clear();
    for (const std::string& path : paths_) states_.push_back(stateOf(path));
}

bool FileWatch::changed() {
    bool any = false;
    for (std::size_t i = 0; i < paths_.size(); ++i) {
        const State now = stateOf(paths_[i]);
        if (now != states_[i]) {
            states_[i] = now;
            any = true;
        }
    }
    return any;
}

FileWatch::State FileWatch::stateOf(const std::string& path) {
    std::error_code ec;
    const auto modified = std::filesystem::last_write_time(path, ec);
    if (ec) return {};
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return {};
    return {true, std::chrono::duration_cast<std::chrono::nanoseconds>(modified.time_since_epoch()).count(), size};
}

}  // namespace raycast
