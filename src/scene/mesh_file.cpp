#include "scene/mesh_file.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <system_error>

#include <fmt/format.h>

#include "scene/limits.h"
#include "scene/read_file.h"

namespace raycast {

namespace {

[[noreturn]] void failToOpen(const std::string& path, int error) {
    throw Error(SourceLocation{path, 0, 0}, fmt::format("cannot open mesh file: {}", std::generic_category().message(error)));
}
[[noreturn]] void failTooLarge(const std::string& path) {
    throw Error(SourceLocation{path, 0, 0}, fmt::format("mesh file is larger than the limit of {} MiB", maxMeshFileBytes >> 20));
}

}  // namespace

MeshFileBytes::MeshFileBytes(const std::string& path) {
    file_ = readFile(path, maxMeshFileBytes);
    switch (file_.problem) {
        case FileBytes::Problem::None: break;
        case FileBytes::Problem::TooLarge: failTooLarge(path);
        case FileBytes::Problem::CannotOpen: failToOpen(path, file_.error);
        case FileBytes::Problem::CannotRead: throw Error(SourceLocation{path, 0, 0}, "cannot read mesh file");
        case FileBytes::Problem::Changed:
            throw Error(SourceLocation{path, 0, 0}, "the mesh file changed while it was being read (is it being written?); nothing was read");
    }
}

void failAtLine(const std::string& path, int line, const std::string& message) {
    throw Error(SourceLocation{path, line, 1}, message);
}

void failAtByte(const std::string& path, std::size_t offset, const std::string& message) {
    throw Error(SourceLocation{path, 0, 0}, fmt::format("at byte offset {}: {}", offset, message));
}

std::string addPolygon(std::span<const std::int64_t> corners, std::size_t vertexCount, MeshArray<std::uint32_t>& indices) {
    if (corners.size() < 3) return fmt::format("a face needs at least 3 vertex indices, found {}", corners.size());
    for (std::int64_t c : corners)
        if (c < 0 || static_cast<std::uint64_t>(c) >= vertexCount)
            return fmt::format("vertex index {} is out of range (the file has {} vertices)", c, vertexCount);
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
        indices.push_back(static_cast<std::uint32_t>(corners[0]));
        indices.push_back(static_cast<std::uint32_t>(corners[k]));
        indices.push_back(static_cast<std::uint32_t>(corners[k + 1]));
    }
    return {};
}

std::string badCoordinates(double x, double y, double z) {
    auto fits = [](double c) { return std::isfinite(static_cast<float>(c)); };
    if (fits(x) && fits(y) && fits(z)) return {};
    return fmt::format("vertex coordinates must be finite float numbers, found {}, {}, {}", x, y, z);
}

namespace {
constexpr std::string_view blanks = " \t\r\v\f";
}  // namespace

bool LineReader::next(std::string_view& line) {
    while (!rest_.empty()) {
        const std::size_t end = rest_.find('\n');
        line = rest_.substr(0, end);
        rest_ = end == std::string_view::npos ? std::string_view{} : rest_.substr(end + 1);
        ++line_;
        if (comment_) line = line.substr(0, line.find(comment_));
        const std::size_t first = line.find_first_not_of(blanks);
        if (first == std::string_view::npos) continue;
        line = line.substr(first, line.find_last_not_of(blanks) - first + 1);
        return true;
    }
    return false;
}

std::string_view Fields::take() {
    const std::size_t first = rest_.find_first_not_of(blanks);
    if (first == std::string_view::npos) {
        rest_ = {};
        return {};
    }
    rest_ = rest_.substr(first);
    const std::size_t end = std::min(rest_.find_first_of(blanks), rest_.size());
    const std::string_view field = rest_.substr(0, end);
    rest_ = rest_.substr(end);
    return field;
}

bool Fields::number(double& value) {
    const std::string_view f = take();
    if (f.empty()) return false;
    const char* begin = f.data() + (f.front() == '+' ? 1 : 0);  // from_chars takes no '+'
    const auto [end, ec] = std::from_chars(begin, f.data() + f.size(), value);
    return ec == std::errc{} && end == f.data() + f.size();
}

bool Fields::integer(std::int64_t& value) {
    const std::string_view f = take();
    if (f.empty()) return false;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
    return ec == std::errc{} && end == f.data() + f.size();
}

bool Fields::word(std::string_view& value) {
    value = take();
    return !value.empty();
}

bool Fields::empty() { return rest_.find_first_not_of(blanks) == std::string_view::npos; }

}  // namespace raycast
