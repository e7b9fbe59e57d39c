#include "scene/read_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <memory>

namespace raycast {
namespace {

FileBytes failure(FileBytes::Problem problem, int error) {
    FileBytes out;
    out.problem = problem;
    out.error = error;
    return out;
}

}  // namespace

FileBytes readFile(const std::string& path, std::uintmax_t maxBytes) {
    FileBytes out;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) return failure(FileBytes::Problem::CannotOpen, errno);
    struct stat status {};
    if (fstat(fileno(file.get()), &status) == 0 && S_ISREG(status.st_mode) && status.st_size > 0) {
        // A regular file in one read of its size, straight into place.
        const auto size = static_cast<std::uintmax_t>(status.st_size);
        if (size > maxBytes) return failure(FileBytes::Problem::TooLarge, 0);
        out.bytes.resize(static_cast<std::size_t>(size));
        const std::size_t got = std::fread(out.bytes.data(), 1, out.bytes.size(), file.get());
        if (std::ferror(file.get())) return failure(FileBytes::Problem::CannotRead, errno);
        if (got != out.bytes.size() || std::fgetc(file.get()) != EOF) return failure(FileBytes::Problem::Changed, 0);
        return out;
    }
    char buffer[1 << 16];
    std::size_t count;
    while ((count = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        if (out.bytes.size() + count > maxBytes) return failure(FileBytes::Problem::TooLarge, 0);
        out.bytes.insert(out.bytes.end(), buffer, buffer + count);
    }
    if (std::ferror(file.get())) return failure(FileBytes::Problem::CannotRead, errno);
    return out;
}

}  // namespace raycast
