#include "scene/load_obj.h"

#include <algorithm>
#include <charconv>
#include <unordered_map>

#include <fmt/format.h>

// The header is the whole library; compiling it here keeps the installed raycast free of a
// run-time dependency (cmake/sources_mesh.cmake takes only its include directory).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

#include "scene/mesh_file.h"

namespace raycast {
namespace {

// Line numbers of the `f` statements, for messages. tinyobjloader reads a malformed number as 0
// and drops short faces without a word, so this pass also checks `v` coordinates and `f` sizes.
struct Statements {
    std::vector<int> faceLines;
};

// Whether a face corner is `v`, `v/vt`, `v//vn` or `v/vt/vn`, each index a nonzero integer that
// fits tinyobjloader's int: it reads indices with atoi, so a fraction, a word or an index beyond
// int would silently become another vertex (4294967299 wraps to 3).
bool validCorner(std::string_view corner) {
    int field = 0;
    for (std::size_t begin = 0; field < 3; ++field) {
        const std::size_t end = std::min(corner.find('/', begin), corner.size());
        const std::string_view index = corner.substr(begin, end - begin);
        if (!(field == 1 && index.empty())) {  // vt may be left out (v//vn)
            int value = 0;
            const auto [stop, ec] = std::from_chars(index.data(), index.data() + index.size(), value);
            if (ec != std::errc{} || stop != index.data() + index.size() || value == 0) return false;
        }
        if (end == corner.size()) return !(field == 1 && index.empty());  // "v/" ends without vt
        begin = end + 1;
    }
    return false;  // a fourth field
}

// Also comments out every `vw` statement: tinyobjloader's own reading of them (skinning weights)
// converts joint ids to int without a range check, undefined behaviour for an id such as 1e97
// (found by fuzz_obj), and raycast does not use the weights. The scan sees the lines and
// statements tinyobjloader will parse (LineEnds::AsTinyObj; a statement starts after blanks),
// so every `vw` it would read is found.
Statements scanStatements(const std::string& path, std::string& text) {
    Statements s;
    LineReader lines(text, '#', LineEnds::AsTinyObj);
    std::string_view line;
    while (lines.next(line)) {
        Fields f(line);
        std::string_view keyword;
        f.word(keyword);
        if (keyword == "f") {
            // tinyobjloader drops faces of fewer than three corners silently.
            int corners = 0;
            for (std::string_view corner; f.word(corner);) {
                ++corners;
                if (!validCorner(corner))
                    failAtLine(path, lines.lineNumber(),
                               fmt::format("expected a face corner 'v', 'v/vt', 'v//vn' or 'v/vt/vn' of nonzero integer indices, found '{}'", corner));
            }
            if (corners < 3) failAtLine(path, lines.lineNumber(), fmt::format("a face needs at least 3 vertex indices, found {}", corners));
            s.faceLines.push_back(lines.lineNumber());
        } else if (keyword == "v") {
            double p[3];
            for (double& c : p)
                if (!f.number(c)) failAtLine(path, lines.lineNumber(), "expected three numbers after 'v'");
            if (std::string bad = badCoordinates(p[0], p[1], p[2]); !bad.empty()) failAtLine(path, lines.lineNumber(), bad);
        } else if (keyword == "vw") {
            text[static_cast<std::size_t>(keyword.data() - text.data())] = '#';
        }
    }
    return s;
}

}  // namespace

MeshGeometry loadObj(const std::string& path) {
    std::string text = readWholeFile(path);
    const Statements statements = scanStatements(path, text);

    tinyobj::ObjReaderConfig config;
    config.triangulate = false;  // fans are made below, where each face's line is known
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(text, "", config)) {
        std::string message = reader.Error();
        while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
        throw Error(SourceLocation{path, 0, 0}, fmt::format("malformed OBJ file: {}", message));
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const std::size_t positionCount = attrib.vertices.size() / 3;
    const std::size_t normalCount = attrib.normals.size() / 3;

    // Smooth when every corner names a normal.
    bool smooth = normalCount > 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes())
        for (const tinyobj::index_t& corner : shape.mesh.indices) smooth &= corner.normal_index >= 0;

    MeshGeometry mesh;
    auto position = [&](std::size_t i) {
        return Float3{attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]};
    };
    std::unordered_map<std::uint64_t, std::uint32_t> vertexOf;  // (position, normal) -> vertex, smooth only
    if (!smooth) {
        mesh.positions.reserve(positionCount);
        for (std::size_t i = 0; i < positionCount; ++i) mesh.positions.push_back(position(i));
    }
    std::vector<std::int64_t> corners;
    std::size_t face = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        std::size_t next = 0;
        for (const unsigned arity : shape.mesh.num_face_vertices) {
            const int line = face < statements.faceLines.size() ? statements.faceLines[face] : 0;
            corners.clear();
            for (unsigned k = 0; k < arity; ++k) {
                const tinyobj::index_t& c = shape.mesh.indices[next + k];
                if (c.vertex_index < 0 || static_cast<std::size_t>(c.vertex_index) >= positionCount)
                    failAtLine(path, line, fmt::format("vertex index {} is out of range (the file has {} vertices)",
                                                       c.vertex_index + 1, positionCount));
                if (!smooth) {
                    corners.push_back(c.vertex_index);
                    continue;
                }
                if (static_cast<std::size_t>(c.normal_index) >= normalCount)
                    failAtLine(path, line, fmt::format("normal index {} is out of range (the file has {} normals)",
                                                       c.normal_index + 1, normalCount));
                const std::uint64_t key = static_cast<std::uint64_t>(c.vertex_index) << 32 | static_cast<std::uint32_t>(c.normal_index);
                auto [it, inserted] = vertexOf.emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
                if (inserted) {
                    mesh.positions.push_back(position(static_cast<std::size_t>(c.vertex_index)));
                    const std::size_t n = static_cast<std::size_t>(c.normal_index);
                    mesh.normals.push_back({attrib.normals[3 * n], attrib.normals[3 * n + 1], attrib.normals[3 * n + 2]});
                }
                corners.push_back(it->second);
            }
            next += arity;
            if (std::string bad = addPolygon(corners, mesh.positions.size(), mesh.indices); !bad.empty())
                failAtLine(path, line, bad);
            ++face;
        }
    }
    return mesh;
}

}  // namespace raycast
