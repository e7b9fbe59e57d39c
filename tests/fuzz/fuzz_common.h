// Shared by the fuzz targets: the loaders that read a path get the input through a temporary
// file of this process (one per target, rewritten for every input, removed at exit).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace raycast::fuzz {

inline std::string writeInput(const std::uint8_t* data, std::size_t size, const char* extension) {
    static const std::string path = [&] {
        const char* dir = std::getenv("TMPDIR");
        std::string p = std::string(dir && *dir ? dir : "/tmp") + "/raycast-fuzz-" + std::to_string(getpid()) + extension;
        static std::string removeAtExit;
        removeAtExit = p;
        std::atexit([] { std::remove(removeAtExit.c_str()); });
        return p;
    }();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (size && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    return path;
}

}  // namespace raycast::fuzz
