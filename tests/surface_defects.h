// Counting the two marks of a primary ray that passed through the nearest surface of a closed
// blob or implicit and found one behind it (issue: holes in molecule surfaces), from the
// pictures the renderer writes:
//   back-facing first hits: a hit whose surface normal (--aov normal) points away from the eye,
//     dot(n, v) > 0 for the pixel-centre ray v; a closed surface seen from outside has none;
//   isolated dark pixels: a hit darker than half the darkest of its 8 neighbours, all of them lit
//     hits (the far surface behind the near one, inside the molecule, is in the near one's
//     shadow). A neighbour is lit when its luminance is at least a tenth of the picture's 99th
//     percentile over hits: the dim rim of a surface turned away from the lights, one pixel wide
//     at a silhouette, is dark beside the lit surface behind it, and is no defect.
// Used by the tests on small pictures and by bench/surface_defects.cpp on full-size renders.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "image/image.h"
#include "render/camera.h"
#include "scene/scene.h"

namespace raycast {

struct SurfaceDefects {
    std::int64_t hits = 0;          // pixels whose centre ray hit something (depth > 0)
    std::int64_t backFacing = 0;    // of those, with dot(n, v) > 0
    std::int64_t isolatedDark = 0;  // darker than half the darkest of 8 lit neighbours
    std::int64_t onOneSurface = 0;  // of those, with neighbours on one surface: depths within 5%
};

// `colour` is the shaded picture (linear), `normal` and `depth` the --aov normal and --aov depth
// pictures of the same scene and size.
inline SurfaceDefects countSurfaceDefects(const Scene& scene, const Image& colour, const Image& normal, const Image& depth) {
    const Camera camera(scene.camera, depth.width, depth.height);
    const auto hit = [&](int x, int y) { return depth.at(x, y).x > 0; };
    const auto luminance = [&](int x, int y) {
        const Colour c = colour.at(x, y);
        return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
    };
    std::vector<double> lit;
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x)
            if (hit(x, y)) lit.push_back(luminance(x, y));
    double litLuminance = 0;
    if (!lit.empty()) {
        const auto p99 = lit.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(lit.size() - 1));
        std::nth_element(lit.begin(), p99, lit.end());
        litLuminance = 0.1 * *p99;
    }
    SurfaceDefects d;
    for (int y = 0; y < depth.height; ++y) {
        for (int x = 0; x < depth.width; ++x) {
            if (!hit(x, y)) continue;
            ++d.hits;
            const Vec3 n = 2 * normal.at(x, y) - Vec3{1, 1, 1};
            if (dot(n, camera.pixelCentreRay(y, x).dir) > 0) ++d.backFacing;
            if (x == 0 || y == 0 || x + 1 == depth.width || y + 1 == depth.height) continue;
            double darkest = HUGE_VAL, nearest = HUGE_VAL, farthest = 0;
            bool enclosed = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    if (dx == 0 && dy == 0) continue;
                    const double l = luminance(x + dx, y + dy);
                    enclosed = enclosed && hit(x + dx, y + dy) && l >= litLuminance;
                    darkest = std::min(darkest, l);
                    nearest = std::min(nearest, static_cast<double>(depth.at(x + dx, y + dy).x));
                    farthest = std::max(farthest, static_cast<double>(depth.at(x + dx, y + dy).x));
                }
            if (enclosed && luminance(x, y) < 0.5 * darkest) {
                ++d.isolatedDark;
                if (farthest <= 1.05 * nearest) ++d.onOneSurface;
            }
        }
    }
    return d;
}

}  // namespace raycast
