#include "scene/load_off.h"

#include <fmt/format.h>

#include "scene/mesh_file.h"

namespace raycast {

MeshGeometry loadOff(const std::string& path) {
    const MeshFileBytes file(path);
    const std::string_view text = file.text();
    LineReader lines(text, '#');
    std::string_view line;
    auto nextLine = [&](const char* what) {
        if (!lines.next(line)) failAtLine(path, lines.lineNumber(), fmt::format("unexpected end of file: expected {}", what));
    };
    nextLine("the OFF header");
    bool normals = false;
    {
        Fields header(line);
        std::string_view word;
        header.word(word);
        if (word.ends_with("OFF")) {
            const std::string_view prefix = word.substr(0, word.size() - 3);
            if (prefix != "" && prefix != "C" && prefix != "N" && prefix != "CN" && prefix != "NC")
                failAtLine(path, lines.lineNumber(), fmt::format("unsupported OFF variant '{}'", word));
            normals = prefix.find('N') != std::string_view::npos;
            if (header.empty()) nextLine("the vertex, face and edge counts");
            else line = line.substr(word.size());  // "OFF 8 6 12" on one line
        }
    }
    std::int64_t vertexCount = 0, faceCount = 0;
    {
        Fields counts(line);
        if (!counts.integer(vertexCount) || !counts.integer(faceCount) || vertexCount < 0 || faceCount < 0)
            failAtLine(path, lines.lineNumber(), "expected the vertex and face counts");
    }
    // Each vertex and face needs a line, so counts beyond the file's size are errors, not allocations.
    // (Compared one at a time: their sum can overflow; fuzz regression off/counts-overflow.)
    if (static_cast<std::uint64_t>(vertexCount) > text.size() ||
        static_cast<std::uint64_t>(faceCount) > text.size() - static_cast<std::size_t>(vertexCount))
        failAtLine(path, lines.lineNumber(), "vertex and face counts exceed what the file can hold");

    MeshGeometry mesh;
    mesh.positions.reserve(static_cast<std::size_t>(vertexCount));
    if (normals) mesh.normals.reserve(static_cast<std::size_t>(vertexCount));
    for (std::int64_t i = 0; i < vertexCount; ++i) {
        nextLine(fmt::format("vertex {} of {}", i, vertexCount).c_str());
        Fields fields(line);
        double p[6];
        for (int k = 0; k < (normals ? 6 : 3); ++k)
            if (!fields.number(p[k]))
                failAtLine(path, lines.lineNumber(), fmt::format("vertex {}: expected {} numbers", i, normals ? 6 : 3));
        if (std::string bad = badCoordinates(p[0], p[1], p[2]); !bad.empty()) failAtLine(path, lines.lineNumber(), bad);
        mesh.positions.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
        if (normals) mesh.normals.push_back({static_cast<float>(p[3]), static_cast<float>(p[4]), static_cast<float>(p[5])});
    }
    std::vector<std::int64_t> corners;
    for (std::int64_t f = 0; f < faceCount; ++f) {
        nextLine(fmt::format("face {} of {}", f, faceCount).c_str());
        Fields fields(line);
        std::int64_t n = 0;
        if (!fields.integer(n) || n < 0) failAtLine(path, lines.lineNumber(), fmt::format("face {}: expected the vertex count", f));
        corners.clear();
        for (std::int64_t k = 0; k < n; ++k) {
            std::int64_t index;
            if (!fields.integer(index))
                failAtLine(path, lines.lineNumber(), fmt::format("face {}: expected {} vertex indices", f, n));
            corners.push_back(index);
        }
        if (std::string bad = addPolygon(corners, mesh.positions.size(), mesh.indices); !bad.empty())
            failAtLine(path, lines.lineNumber(), fmt::format("face {}: {}", f, bad));
    }
    return mesh;
}

}  // namespace raycast
