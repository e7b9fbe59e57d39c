#include "scene/read_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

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

void FileBytes::Unmap::operator()(const char* address) const { munmap(const_cast<char*>(address), size); }

FileBytes readFile(const std::string& path, std::uintmax_t maxBytes) {
    FileBytes out;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) return failure(FileBytes::Problem::CannotOpen, errno);
    struct stat status {};
    if (fstat(fileno(file.get()), &status) == 0 && S_ISREG(status.st_mode)) {
        if (static_cast<std::uintmax_t>(status.st_size) > maxBytes) return failure(FileBytes::Problem::TooLarge, 0);
        out.bytes.reserve(static_cast<std::size_t>(status.st_size));
    }
    char buffer[1 << 16];
    std::size_t count;
    while ((count = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        if (out.bytes.size() + count > maxBytes) return failure(FileBytes::Problem::TooLarge, 0);
        out.bytes.append(buffer, count);
    }
    if (std::ferror(file.get())) return failure(FileBytes::Problem::CannotRead, errno);
    return out;
}

FileBytes mapFile(const std::string& path, std::uintmax_t maxReadBytes) {
    const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return failure(FileBytes::Problem::CannotOpen, errno);
    struct stat status {};
    const bool regular = fstat(fd, &status) == 0 && S_ISREG(status.st_mode) && status.st_size > 0;
    if (!regular) {
        close(fd);
        return readFile(path, maxReadBytes);  // also an empty file: nothing to map
    }
    const auto size = static_cast<std::size_t>(status.st_size);
    void* address = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    const int error = errno;
    close(fd);  // the mapping keeps the file
    if (address == MAP_FAILED) return failure(FileBytes::Problem::CannotRead, error);
    madvise(address, size, MADV_SEQUENTIAL);  // read once, front to back: read ahead, drop behind
    FileBytes out;
    out.mapping = std::unique_ptr<const char, FileBytes::Unmap>(static_cast<const char*>(address), FileBytes::Unmap{size});
    out.mappedSize = size;
    return out;
}

}  // namespace raycast
