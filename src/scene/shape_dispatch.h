// Per-kind dispatch over a scene's flat shape arrays: one switch instead of virtual calls
// (DESIGN.md, pattern 2). Adding a surface kind means adding one case to each function here.
#pragma once

#include "scene/scene.h"

namespace raycast {

inline const TriangleMesh& meshOf(const Scene& scene, ShapeRef s) { return scene.meshData[scene.meshes[s.index].mesh]; }

inline Aabb shapeBounds(const Scene& scene, ShapeRef s) {
    switch (s.kind) {
        case ShapeKind::Plane: return bounds(scene.planes[s.index]);
        case ShapeKind::Sphere: return bounds(scene.spheres[s.index]);
        case ShapeKind::Cylinder: return bounds(scene.cylinders[s.index]);
        case ShapeKind::Triangle: return bounds(scene.triangles[s.index]);
        case ShapeKind::Quadric: return bounds(scene.quadrics[s.index]);
        case ShapeKind::Blob: return bounds(scene.blobs[s.index]);
        case ShapeKind::Implicit: return bounds(scene.implicits[s.index]);
        case ShapeKind::Mesh: return bounds(scene.meshes[s.index]);
    }
    return {};
}

inline bool intersectShape(const Scene& scene, ShapeRef s, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    switch (s.kind) {
        case ShapeKind::Plane: return intersect(scene.planes[s.index], ray, tMin, tMax, hit);
        case ShapeKind::Sphere: return intersect(scene.spheres[s.index], ray, tMin, tMax, hit);
        case ShapeKind::Cylinder: return intersect(scene.cylinders[s.index], ray, tMin, tMax, hit);
        case ShapeKind::Triangle: return intersect(scene.triangles[s.index], ray, tMin, tMax, hit);
        case ShapeKind::Quadric: return intersect(scene.quadrics[s.index], ray, tMin, tMax, hit);
        case ShapeKind::Blob: return intersect(scene.blobs[s.index], ray, tMin, tMax, hit);
        case ShapeKind::Implicit: return intersect(scene.implicits[s.index], ray, tMin, tMax, hit);
        case ShapeKind::Mesh: return intersect(scene.meshes[s.index], meshOf(scene, s), ray, tMin, tMax, hit);
    }
    return false;
}

inline Vec3 shapeNormal(const Scene& scene, ShapeRef s, const Vec3& p, const SurfaceHit& hit) {
    switch (s.kind) {
        case ShapeKind::Plane: return normalAt(scene.planes[s.index], p, hit);
        case ShapeKind::Sphere: return normalAt(scene.spheres[s.index], p, hit);
        case ShapeKind::Cylinder: return normalAt(scene.cylinders[s.index], p, hit);
        case ShapeKind::Triangle: return normalAt(scene.triangles[s.index], p, hit);
        case ShapeKind::Quadric: return normalAt(scene.quadrics[s.index], p, hit);
        case ShapeKind::Blob: return normalAt(scene.blobs[s.index], p, hit);
        case ShapeKind::Implicit: return normalAt(scene.implicits[s.index], p, hit);
        case ShapeKind::Mesh: return normalAt(scene.meshes[s.index], meshOf(scene, s), p, hit);
    }
    return {0, 0, 1};
}

// Whether the shape blocks the ray within tMin < t < tMax (shadow rays): meshes stop at the
// first triangle found instead of searching for the nearest.
inline bool occludedShape(const Scene& scene, ShapeRef s, const Ray& ray, double tMin, double tMax) {
    if (s.kind == ShapeKind::Mesh) return occluded(scene.meshes[s.index], meshOf(scene, s), ray, tMin, tMax);
    SurfaceHit ignored;
    return intersectShape(scene, s, ray, tMin, tMax, ignored);
}

}  // namespace raycast
