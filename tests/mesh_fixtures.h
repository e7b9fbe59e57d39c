// Closed meshes built in code for the mesh tests: a subdivided icosahedron (convex, every
// vertex shared by five or six triangles) and an axis-aligned cube (edges and vertices that
// axis-aligned rays can meet exactly).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "geometry/mesh_geometry.h"

namespace raycast::test {

inline MeshGeometry icosphere(int subdivisions, bool withNormals = false) {
    const float t = 1.6180339887f;
    MeshGeometry m;
    m.positions = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    m.indices = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
    auto unit = [](Float3 p) {
        const float l = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
        return Float3{p.x / l, p.y / l, p.z / l};
    };
    for (Float3& p : m.positions) p = unit(p);
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            auto key = std::minmax(a, b);
            auto [it, inserted] = midpoints.emplace(key, static_cast<std::uint32_t>(m.positions.size()));
            if (inserted) {
                const Float3 p = m.positions[a], q = m.positions[b];
                m.positions.push_back(unit({(p.x + q.x) / 2, (p.y + q.y) / 2, (p.z + q.z) / 2}));
            }
            return it->second;
        };
        MeshArray<std::uint32_t> next;
        for (std::size_t f = 0; f < m.indices.size(); f += 3) {
            const std::uint32_t a = m.indices[f], b = m.indices[f + 1], c = m.indices[f + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        m.indices = std::move(next);
    }
    if (withNormals) m.normals = m.positions;
    return m;
}

// The cube [-1, 1]^3, two triangles per face, counter-clockwise seen from outside.
inline MeshGeometry cube() {
    MeshGeometry m;
    m.positions = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
    m.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 2, 3, 7, 2, 7, 6, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
    return m;
}

// An OBJ file in the test's temporary folder, with vertex normals when the geometry has them.
inline void writeObj(const MeshGeometry& m, const std::string& name) {
    std::ofstream out(testing::TempDir() + name);
    for (const Float3& p : m.positions) out << fmt::format("v {} {} {}\n", p.x, p.y, p.z);
    for (const Float3& n : m.normals) out << fmt::format("vn {} {} {}\n", n.x, n.y, n.z);
    for (std::size_t i = 0; i < m.indices.size(); i += 3) {
        const auto a = m.indices[i] + 1, b = m.indices[i + 1] + 1, c = m.indices[i + 2] + 1;
        if (m.normals.empty()) out << fmt::format("f {} {} {}\n", a, b, c);
        else out << fmt::format("f {0}//{0} {1}//{1} {2}//{2}\n", a, b, c);
    }
}

}  // namespace raycast::test
