// The two marks of a primary ray that passed through the nearest surface of a closed blob or
// implicit and found one behind it (issue: holes in molecule surfaces), found in the pictures
// the renderer writes:
//   back-facing first hits: a hit whose surface normal (--aov normal) points away from the eye,
//     dot(n, v) > 0 for the pixel-centre ray v; a closed surface seen from outside has none;
//   isolated dark pixels: a hit darker than half the darkest of its 8 neighbours, all of them lit
//     hits (the far surface behind the near one, inside the molecule, is in the near one's
//     shadow). A neighbour is lit when its luminance is at least a tenth of the picture's 99th
//     percentile over hits.
// A correct picture has isolated dark pixels too: a rim turned away from the lights beside the
// lit surface behind it, a one-pixel shadow. So each is checked by brute force (for scenes of
// blobs and implicits): its first hit must be the first point of the pixel's ray inside a
// surface (f >= 0 for a blob, f <= 0 for an implicit) on a march in steps of 1e-4 of the largest
// object's box, and each light that faces the surface must be shadowed exactly when such a march
// along the shadow ray finds a surface. The ones that fail are the defects.
// Used by the tests on small pictures and by bench/surface_defects.cpp on full-size renders.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "accel/scene_accel.h"
#include "image/image.h"
#include "render/camera.h"
#include "render/shading.h"
#include "scene/scene.h"

namespace raycast {

struct SurfaceDefects {
    std::int64_t hits = 0;             // pixels whose centre ray hit something (depth > 0)
    std::int64_t backFacing = 0;       // of those, with dot(n, v) > 0
    std::int64_t isolatedDark = 0;     // darker than half the darkest of 8 lit neighbours
    std::int64_t unexplainedDark = 0;  // of those, shaded otherwise than a brute-force march says
};

namespace detail {

// Blobs and implicits are never transformed, so their own coordinates are the world's.
inline bool insideSomeSurface(const SceneAccel& accel, const Vec3& p) {
    const Scene& scene = accel.scene();
    for (std::uint32_t i = 0; i < scene.blobs.size(); ++i)
        if (accel.inner().blobs.field(scene.blobs[i], i, p) >= 0) return true;
    for (const Implicit& implicit : scene.implicits) {
        const Aabb& b = implicit.box;
        const bool inBox = p.x >= b.lo.x && p.y >= b.lo.y && p.z >= b.lo.z && p.x <= b.hi.x && p.y <= b.hi.y && p.z <= b.hi.z;
        if (inBox && implicit.f.eval(p.x, p.y, p.z) <= 0) return true;
    }
    return false;
}

// The first t in (t0, t1) where the ray is inside a surface, by steps of h; t1 if none.
inline double marchInside(const SceneAccel& accel, const Ray& ray, double t0, double t1, double h) {
    for (double t = t0 + h; t < t1; t += h)
        if (insideSomeSurface(accel, ray.at(t))) return t;
    return t1;
}

// Whether the pixel's first hit and shadows are what a brute-force march says they must be.
inline bool shadedAsBruteForceSays(const Scene& scene, const SceneAccel& accel, const Camera& camera, int x, int y) {
    Aabb box;
    double step = 0;
    for (std::uint32_t object = 0; object < scene.objects.size(); ++object) {
        const Aabb b = accel.worldBounds(object);
        box.grow(b);
        step = std::max(step, 1e-4 * length(b.extent()));
    }
    const Ray ray = camera.pixelCentreRay(y, x);
    Hit hit;
    double t0 = 0, t1 = INFINITY;
    if (!accel.intersect(ray, 0, INFINITY, hit) || !clipToBox(box, ray, t0, t1)) return false;
    if (marchInside(accel, ray, t0, hit.surface.t, step) < hit.surface.t - 2 * step) return false;  // an earlier surface
    const SurfacePoint sp = surfacePoint(accel, ray, hit);
    const Vec3 origin = sp.p + sp.offset * sp.spawnNormal;  // as Shader::shade spawns it
    for (const Light& light : scene.lights) {
        const Vec3 towards = light.kind == Light::Kind::Point ? light.position - sp.p : -light.direction;
        const double distance = light.kind == Light::Kind::Point ? length(towards) : INFINITY;
        const Ray shadow{origin, normalize(towards)};
        if (dot(sp.normal, shadow.dir) <= 0) continue;
        double s0 = 0, s1 = INFINITY;
        clipToBox(box, shadow, s0, s1);
        const double end = std::min(distance, s1);
        if (accel.occluded(shadow, 0, distance) != (marchInside(accel, shadow, 0, end, step) < end)) return false;
    }
    return true;
}

}  // namespace detail

// `colour` is the shaded picture (linear), `normal` and `depth` the --aov normal and --aov depth
// pictures of the same scene and size, rendered through `accel`.
inline SurfaceDefects findSurfaceDefects(const Scene& scene, const SceneAccel& accel, const Image& colour,
                                         const Image& normal, const Image& depth) {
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
            double darkest = HUGE_VAL;
            bool enclosed = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    if (dx == 0 && dy == 0) continue;
                    const double l = luminance(x + dx, y + dy);
                    enclosed = enclosed && hit(x + dx, y + dy) && l >= litLuminance;
                    darkest = std::min(darkest, l);
                }
            if (!enclosed || !(luminance(x, y) < 0.5 * darkest)) continue;
            ++d.isolatedDark;
            d.unexplainedDark += !detail::shadedAsBruteForceSays(scene, accel, camera, x, y);
        }
    }
    return d;
}

}  // namespace raycast
