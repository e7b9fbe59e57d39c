#include "render/shading.h"

#include <algorithm>
#include <cmath>

namespace raycast {
namespace {

// Spawned rays start off the surface by a distance proportional to the magnitude of the
// numbers that produced the hit point, never by a fixed epsilon, so there is no acne at any
// scene scale (Wachter and Binder, "A Fast and Robust Method for Avoiding Self-Intersection",
// Ray Tracing Gems ch. 6; pbrt-v4 OffsetRayOrigin). p = o + t v carries a rounding error of a
// few ulps of max(|o|, t) <= |p| + t; the root solvers add more near tangency, so the margin is
// generous (2^-28 relative, ~10^7 double ulps) yet far below any visible feature.
constexpr double relativeOffset = 0x1.0p-28;

}  // namespace

SurfacePoint surfacePoint(const SceneAccel& accel, const Ray& ray, const Hit& hit, TraversalScratch& scratch) {
    SurfacePoint sp;
    sp.p = ray.at(hit.surface.t);
    const SurfaceDetail surface = accel.surfaceAt(hit, sp.p, scratch);
    sp.geometricNormal = surface.normal;
    sp.diffuse = surface.diffuse;
    sp.spawnNormal = dot(sp.geometricNormal, ray.dir) > 0 ? -sp.geometricNormal : sp.geometricNormal;
    // The shading normal (smooth, for a mesh with vertex normals) on the side the ray came from;
    // spawned rays still leave along the geometric normal.
    sp.normal = dot(surface.shadingNormal, sp.spawnNormal) < 0 ? -surface.shadingNormal : surface.shadingNormal;
    sp.offset = std::max(relativeOffset * (maxComponent(abs(sp.p)) + std::fabs(hit.surface.t) * length(ray.dir)),
                         surface.offset);
    return sp;
}

Colour Shader::trace(const Ray& ray, int depth, std::uint64_t& rays, const TileEntry& entry,
                     TraversalScratch& scratch) const {
    ++rays;
    Hit hit;
    if (!accel_.intersect(ray, 0.0, INFINITY, hit, entry, scratch)) return scene_.image.background;
    return shade(ray, hit, depth, rays, scratch);
}

Colour Shader::shade(const Ray& ray, const Hit& hit, int depth, std::uint64_t& rays, TraversalScratch& scratch) const {
    const Material& m = scene_.materials[scene_.objects[hit.object].material];
    const SurfacePoint sp = surfacePoint(accel_, ray, hit, scratch);
    const Vec3 origin = sp.p + sp.offset * sp.spawnNormal;  // on the side the ray came from
    const Vec3 V = -ray.dir;

    Colour colour = m.ambient;
    for (const Light& light : scene_.lights) {
        Vec3 L;
        double distance;
        if (light.kind == Light::Kind::Point) {
            L = light.position - sp.p;
            distance = length(L);
            L = L / distance;
        } else {
            L = -light.direction;
            distance = INFINITY;
        }
        const double nDotL = dot(sp.normal, L);
        if (nDotL <= 0) continue;  // the light is behind the surface: the surface itself shadows it
        ++rays;
        if (accel_.occluded({origin, L}, 0.0, distance, scratch)) continue;
        colour += sp.diffuse * light.intensity * nDotL;
        if (m.specular != Colour{}) {
            const Vec3 R = 2.0 * nDotL * sp.normal - L;
            const double rDotV = dot(R, V);
            if (rDotV > 0) colour += m.specular * light.intensity * std::pow(rDotV, m.shininess);
        }
    }
    if (m.reflection > 0 && depth < scene_.image.maxDepth) {
        const Ray reflected{origin, normalize(reflect(ray.dir, sp.normal))};
        colour += m.reflection * trace(reflected, depth + 1, rays, rootEntry, scratch);
    }
    return colour;
}

}  // namespace raycast
