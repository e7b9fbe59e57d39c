#include "render/shading.h"

#include <cmath>

#include "scene/shape_dispatch.h"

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

SurfacePoint surfacePoint(const Scene& scene, const Ray& ray, const Hit& hit) {
    SurfacePoint sp;
    const ShapeRef shape = scene.objects[hit.object].shape;
    sp.p = ray.at(hit.surface.t);
    sp.diffuse = scene.materials[scene.objects[hit.object].material].diffuse;
    if (shape.kind == ShapeKind::Blob) {
        const BlobShading shading = shadingAt(scene.blobs[shape.index], sp.p, sp.diffuse);
        sp.geometricNormal = shading.normal;
        sp.diffuse = shading.diffuse;
    } else {
        sp.geometricNormal = shapeNormal(scene, shape, sp.p, hit.surface);
    }
    sp.spawnNormal = dot(sp.geometricNormal, ray.dir) > 0 ? -sp.geometricNormal : sp.geometricNormal;
    sp.normal = sp.spawnNormal;
    sp.offset = relativeOffset * (maxComponent(abs(sp.p)) + std::fabs(hit.surface.t) * length(ray.dir));
    if (shape.kind == ShapeKind::Mesh) {
        // Smooth shading from the file's vertex normals, on the side the ray came from; spawned
        // rays still leave along the triangle's own normal, by the float test's margin.
        const MeshInstance& instance = scene.meshes[shape.index];
        const TriangleMesh& mesh = scene.meshData[instance.mesh];
        const Vec3 n = shadingNormalAt(instance, mesh, hit.surface, sp.geometricNormal);
        sp.normal = dot(n, sp.spawnNormal) < 0 ? -n : n;
        sp.offset = std::max(sp.offset, spawnOffset(instance, mesh, sp.p, hit.surface));
    } else if (shape.kind == ShapeKind::Blob) {
        sp.offset = std::max(sp.offset, spawnOffset(scene.blobs[shape.index]));
    } else if (shape.kind == ShapeKind::Implicit) {
        sp.offset = std::max(sp.offset, spawnOffset(scene.implicits[shape.index]));
    }
    return sp;
}

Colour Shader::trace(const Ray& ray, int depth, std::uint64_t& rays, const TileEntry& entry) const {
    ++rays;
    Hit hit;
    if (!accel_.intersect(ray, 0.0, INFINITY, hit, entry)) return scene_.image.background;
    return shade(ray, hit, depth, rays);
}

Colour Shader::shade(const Ray& ray, const Hit& hit, int depth, std::uint64_t& rays) const {
    const Material& m = scene_.materials[scene_.objects[hit.object].material];
    const SurfacePoint sp = surfacePoint(scene_, ray, hit);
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
        if (accel_.occluded({origin, L}, 0.0, distance)) continue;
        colour += sp.diffuse * light.intensity * nDotL;
        if (m.specular != Colour{}) {
            const Vec3 R = 2.0 * nDotL * sp.normal - L;
            const double rDotV = dot(R, V);
            if (rDotV > 0) colour += m.specular * light.intensity * std::pow(rDotV, m.shininess);
        }
    }
    if (m.reflection > 0 && depth < scene_.image.maxDepth) {
        const Ray reflected{origin, normalize(reflect(ray.dir, sp.normal))};
        colour += m.reflection * trace(reflected, depth + 1, rays);
    }
    return colour;
}

}  // namespace raycast
