// The atom clusters of bench/povray/make_cluster.py, built in memory for the benchmarks and the
// tests: a cubic lattice of spacing 1.5 A with a hashed jitter of up to 0.25 A per axis, the n
// points nearest the centre, and the camera that frames them (the cluster fills about 90% of the
// picture's height). The hash mirrors make_cluster.py, so the atoms are the same to the last bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <tuple>
#include <vector>

#include "geometry/blob.h"
#include "scene/scene.h"

namespace raycast::cluster {

inline constexpr double spacing = 1.5, jitter = 0.25;

// An integer hash (Thomas Mueller's 32-bit mix).
inline std::uint32_t mix(std::uint32_t h) {
    h ^= h >> 16;
    h *= 0x45d9f3bu;
    h ^= h >> 16;
    h *= 0x45d9f3bu;
    h ^= h >> 16;
    return h;
}

inline double jitterOf(int i, int j, int k, int axis) {
    const std::uint32_t h = mix((std::uint32_t(i) * 73856093u) ^ (std::uint32_t(j) * 19349663u) ^
                                (std::uint32_t(k) * 83492791u) ^ (std::uint32_t(axis) * 2654435761u));
    return jitter * (h / 4294967296.0 * 2 - 1);
}

inline std::vector<Vec3> atoms(int n) {
    const int m = static_cast<int>(std::ceil(std::cbrt(3.0 * n / (4 * std::numbers::pi)))) + 2;
    std::vector<std::tuple<double, int, int, int, Vec3>> points;
    for (int i = -m; i <= m; ++i)
        for (int j = -m; j <= m; ++j)
            for (int k = -m; k <= m; ++k) {
                const Vec3 p{spacing * i + jitterOf(i, j, k, 0), spacing * j + jitterOf(i, j, k, 1),
                             spacing * k + jitterOf(i, j, k, 2)};
                points.emplace_back(p.x * p.x + p.y * p.y + p.z * p.z, i, j, k, p);
            }
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
        return std::tie(std::get<0>(a), std::get<1>(a), std::get<2>(a), std::get<3>(a)) <
               std::tie(std::get<0>(b), std::get<1>(b), std::get<2>(b), std::get<3>(b));
    });
    std::vector<Vec3> result;
    for (int a = 0; a < n; ++a) result.push_back(std::get<4>(points[a]));
    return result;
}

// make_cluster.py --dense: atom a has sigma hashed uniformly in [sigmaLo, sigmaHi]; every length
// is multiplied by `scale`.
inline std::vector<BlobTerm> denseTerms(int n, double sigmaLo, double sigmaHi, double scale) {
    std::vector<BlobTerm> terms;
    const std::vector<Vec3> centres = atoms(n);
    for (std::uint32_t a = 0; a < centres.size(); ++a) {
        const double sigma = sigmaLo + (sigmaHi - sigmaLo) * (mix(a * 2654435761u) / 4294967296.0);
        terms.push_back({scale * centres[a], scale * Vec3{sigma, sigma, sigma}, 1});
    }
    return terms;
}

// The camera of make_cluster.py, its lengths times `scale`.
inline CameraSettings camera(int n, double scale = 1) {
    const double radius = spacing * std::cbrt(3.0 * n / (4 * std::numbers::pi)) + 1.7;
    const double distance = radius / std::tan(20 * std::numbers::pi / 180) / 0.9;
    CameraSettings c;
    c.position = scale * Vec3{0.3 * distance, 0.4 * distance, -distance * std::sqrt(1 - 0.25)};
    c.lookAt = {0, 0, 0};
    c.fovY = 40;
    return c;
}

// make_cluster.py --dense's scene: n atoms, sigma 0.6 to 1.0, T = 0.6, every length times
// `scale`, two lights.
inline Scene denseScene(int n, double scale, int width, int height) {
    Scene scene;
    scene.image.width = width;
    scene.image.height = height;
    scene.camera = camera(n, scale);
    const Vec3 eye = scene.camera.position;
    scene.lights.push_back({Light::Kind::Directional, {}, normalize(Vec3{-1, -1, 1}), {0.8, 0.8, 0.8}});
    scene.lights.push_back({Light::Kind::Point, {-eye.z, eye.y, eye.x}, {}, {0.5, 0.5, 0.5}});
    scene.blobs.push_back(makeBlob(denseTerms(n, 0.6, 1.0, scale), 0.6, false));
    scene.objects.push_back({{ShapeKind::Blob, 0}, 0});
    return scene;
}

}  // namespace raycast::cluster
