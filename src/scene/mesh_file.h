// What the mesh loaders share: reading a whole file, error locations, and the checks every
// format needs (finite coordinates, indices in range, triangle fans).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "geometry/mesh_geometry.h"

namespace raycast {

// The bytes of a mesh file, for as long as this object lives; an Error naming the file when it
// cannot be read or is larger than the limit (scene/limits.h). A regular file is mapped read-only:
// its pages are the kernel's page cache, so a loader reads them with no copy and no fresh memory
// to fault in, and they are let go as soon as the loader is done (docs/meshes.md, "Loading").
// Anything else (a pipe, a device) is read into memory.
class MeshFileBytes {
public:
    explicit MeshFileBytes(const std::string& path);
    ~MeshFileBytes();
    MeshFileBytes(const MeshFileBytes&) = delete;
    MeshFileBytes& operator=(const MeshFileBytes&) = delete;

    std::string_view text() const { return text_; }

private:
    void*            map_ = nullptr;  // the mapping, when the file is mapped
    std::size_t      mapped_ = 0;
    std::string      read_;           // the bytes, when it is not
    std::string_view text_;
};

[[noreturn]] void failAtLine(const std::string& path, int line, const std::string& message);
[[noreturn]] void failAtByte(const std::string& path, std::size_t offset, const std::string& message);

// Appends the fan (c0, c1, c2), (c0, c2, c3), ... of one polygon to `indices`. Returns an empty
// string, or what is wrong: fewer than three corners, or an index outside [0, vertexCount).
std::string addPolygon(std::span<const std::int64_t> corners, std::size_t vertexCount, MeshArray<std::uint32_t>& indices);

// An empty string, or why (x, y, z) cannot be a vertex: NaN, infinite, or beyond float's range.
std::string badCoordinates(double x, double y, double z);

// The lines of a text, with what follows `comment` (when not 0) and surrounding blanks removed;
// lines left empty are skipped. Lines end at '\n'.
class LineReader {
public:
    explicit LineReader(std::string_view text, char comment = 0) : rest_(text), comment_(comment) {}

    bool next(std::string_view& line);  // false at the end of the text
    int lineNumber() const { return line_; }  // 1-based number of the line last returned
    std::size_t consumed(std::string_view text) const { return text.size() - rest_.size(); }

private:
    std::string_view rest_;
    char comment_;
    int line_ = 0;
};

// Whitespace-separated numbers of one line, taken in order.
class Fields {
public:
    explicit Fields(std::string_view line) : rest_(line) {}

    bool number(double& value);        // false when no field is left or it is not a number
    bool integer(std::int64_t& value);  // false when no field is left or it is not an integer
    bool word(std::string_view& value);
    bool empty();

private:
    std::string_view take();
    std::string_view rest_;
};

}  // namespace raycast
