#include "scene/read_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <memory>

namespace raycast {

FileBytes readFile(const std::string& path, std::uintmax_t maxBytes) {
    FileBytes out;
    const auto fail = [&](FileBytes::Problem problem, int error) {
        out.bytes.clear();
        out.problem = problem;
        out.error = error;
        return std::move(out);
    };
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) return fail(FileBytes::Problem::CannotOpen, errno);
    struct stat status {};
    if (fstat(fileno(file.get()), &status) == 0 && S_ISREG(status.st_mode)) {
        if (static_cast<std::uintmax_t>(status.st_size) > maxBytes) return fail(FileBytes::Problem::TooLarge, 0);
        out.bytes.reserve(static_cast<std::size_t>(status.st_size));
    }
    char buffer[1 << 16];
    std::size_t count;
    while ((count = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        if (out.bytes.size() + count > maxBytes) return fail(FileBytes::Problem::TooLarge, 0);
        out.bytes.append(buffer, count);
    }
    if (std::ferror(file.get())) return fail(FileBytes::Problem::CannotRead, errno);
    return out;
}

}  // namespace raycast
