// The meshes the mesh and GPU benchmarks render (bench/mesh_bench.cpp, bench/gpu_bench.cpp): a
// ~70k-triangle bumpy torus knot and 64 transformed copies of it (~4.5M triangles), written as
// binary PLY files, and the camera and light that frame a mesh.
#pragma once

#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <string>

#include "core/aabb.h"
#include "geometry/mesh.h"
#include "scene/scene.h"

namespace raycast {

// A (2, 3) torus knot tube with bumps: closed, self-occluding, and irregular enough that the
// BVH has real work, like a scanned model. 875 x 40 x 2 = 70,000 triangles.
inline MeshGeometry bumpyKnot() {
    constexpr int around = 875, tube = 40;
    auto curve = [](double s) {
        const double r = 2 + std::cos(3 * s);
        return Vec3{r * std::cos(2 * s), r * std::sin(2 * s), -std::sin(3 * s)};
    };
    MeshGeometry m;
    for (int i = 0; i < around; ++i) {
        const double s = 2 * std::numbers::pi * i / around, h = 1e-4;
        const Vec3 c = curve(s), d1 = (curve(s + h) - curve(s - h)) / (2 * h);
        const Vec3 d2 = (curve(s + h) - 2.0 * c + curve(s - h)) / (h * h);
        const Vec3 t = normalize(d1), b = normalize(cross(d1, d2)), n = cross(b, t);  // Frenet frame
        for (int j = 0; j < tube; ++j) {
            const double a = 2 * std::numbers::pi * j / tube;
            const double r = 0.55 * (1 + 0.08 * std::sin(17 * s) * std::sin(5 * a) + 0.04 * std::sin(61 * s + 3 * a));
            const Vec3 p = c + r * (std::cos(a) * n + std::sin(a) * b);
            m.positions.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
        }
    }
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < tube; ++j) {
            const auto at = [&](int a, int b) { return static_cast<std::uint32_t>((a % around) * tube + b % tube); };
            m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return m;
}

// 64 copies on a 4 x 4 x 4 grid, each rotated and scaled a little differently.
inline MeshGeometry sixtyFourCopies(const MeshGeometry& one) {
    MeshGeometry m;
    m.positions.reserve(64 * one.positions.size());
    m.indices.reserve(64 * one.indices.size());
    for (int k = 0; k < 64; ++k) {
        const Affine place = scaleRotateTranslate(Vec3{1, 1, 1} * (0.8 + 0.01 * k), {17.0 * k, 29.0 * k, 41.0 * k},
                                                  {8.0 * (k % 4) - 12, 8.0 * (k / 4 % 4) - 12, 8.0 * (k / 16) - 12});
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        for (const Float3& p : one.positions) {
            const Vec3 q = place.point({p.x, p.y, p.z});
            m.positions.push_back({static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)});
        }
        for (std::uint32_t i : one.indices) m.indices.push_back(base + i);
    }
    return m;
}

inline void writeBinaryPly(const MeshGeometry& m, const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\ncomment raycast mesh_bench\n"
        << "element vertex " << m.positions.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "element face " << m.triangleCount() << "\nproperty list uchar int vertex_indices\nend_header\n";
    out.write(reinterpret_cast<const char*>(m.positions.data()), static_cast<std::streamsize>(m.positions.size() * sizeof(Float3)));
    for (std::size_t f = 0; f < m.indices.size(); f += 3) {
        out.put(3);
        out.write(reinterpret_cast<const char*>(&m.indices[f]), 3 * sizeof(std::uint32_t));
    }
}

// Writes the knot to `small` and its 64 copies to `large`.
inline void writeBenchMeshes(const std::string& small, const std::string& large) {
    const MeshGeometry one = bumpyKnot();
    writeBinaryPly(one, small);
    writeBinaryPly(sixtyFourCopies(one), large);
}

// Camera and light framing a mesh's bounds the same way whatever its size.
struct MeshFraming {
    CameraSettings camera;
    Vec3 light;
};
inline MeshFraming frame(const MeshGeometry& m) {
    Aabb b;
    for (const Float3& p : m.positions) b.grow(Vec3{p.x, p.y, p.z});
    const double radius = 0.5 * length(b.extent());
    MeshFraming v;
    v.camera.lookAt = b.centre();
    v.camera.position = b.centre() + radius * Vec3{0.35, 0.45, 2.2};
    v.camera.fovY = 40;
    v.light = b.centre() + radius * Vec3{-2, 3, 2.5};
    return v;
}

}  // namespace raycast
