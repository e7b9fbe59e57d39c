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
#include "scene/read_file.h"

namespace raycast {

// The bytes of a mesh file, for as long as this object lives; an Error naming the file when it
// cannot be read, is larger than the limit (scene/limits.h) or changes while it is read. The file
// is read into memory (scene/read_file.h), not mapped: a mapped file truncated while a loader
// reads it (an exporter rewriting it) raises SIGBUS, which no error message can follow. The
// loaders parse these bytes straight into the mesh's arrays, and the bytes go when the loader
// is done with them, so the text is held once and only while the mesh is built
// (docs/meshes.md, "Loading").
class MeshFileBytes {
public:
    explicit MeshFileBytes(const std::string& path);

    std::string_view text() const { return file_.text(); }

private:
    FileBytes file_;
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
