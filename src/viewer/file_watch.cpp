#include "viewer/file_watch.h"

#include <sys/stat.h>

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
    struct stat info;
    if (::stat(path.c_str(), &info) != 0) return {};
    return {true, static_cast<std::int64_t>(info.st_mtim.tv_sec) * 1'000'000'000 + info.st_mtim.tv_nsec,
            static_cast<std::int64_t>(info.st_size), static_cast<std::uint64_t>(info.st_ino)};
}

}  // namespace raycast
