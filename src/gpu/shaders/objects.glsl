// One switch over the surface kinds (the CPU's scene/shape_dispatch.h). Kinds absent from the
// scene are compiled out (HAS_*). The kernel calls this from one place only (the scene traversal,
// called from one place in the shading loop): GLSL inlines every call, and each call site would
// be another copy of every surface's code to compile and to hold registers for.

// The nearest hit with tMin < t < tMax, or with anyHit (shadow rays) any hit: meshes then stop at
// the first triangle they find.
bool intersectObject(uint object, Ray ray, float tMin, float tMax, bool anyHit, inout Hit hit) {
    switch (objects[object].x) {
#if HAS_PLANE
        case KIND_PLANE: return intersectPlane(object, ray, tMin, tMax, hit);
#endif
#if HAS_SPHERE
        case KIND_SPHERE: return intersectSphere(object, ray, tMin, tMax, hit);
#endif
#if HAS_CYLINDER
        case KIND_CYLINDER: return intersectCylinder(object, ray, tMin, tMax, hit);
#endif
#if HAS_TRIANGLE
        case KIND_TRIANGLE: return intersectTriangle(object, ray, tMin, tMax, hit);
#endif
#if HAS_QUADRIC
        case KIND_QUADRIC: return intersectQuadric(object, ray, tMin, tMax, hit);
#endif
#if HAS_MESH
        case KIND_MESH: return intersectMesh(object, ray, tMin, tMax, anyHit, hit);
#endif
#if HAS_BLOB
        case KIND_BLOB: return intersectBlob(object, ray, tMin, tMax, hit);
#endif
#if HAS_IMPLICIT
        case KIND_IMPLICIT: return intersectImplicit(object, ray, tMin, tMax, hit);
#endif
        default: return false;
    }
}
