// One switch over the surface kinds (the CPU's accel/shape_queries.h), and the one place where
// an object's transform is applied (as SceneAccel does): its ray goes into the object's own
// coordinates, its normals come back by the inverse transpose and its spawn offset is stretched
// with the transform. Kinds absent from the scene are compiled out (HAS_*). The kernel calls
// intersectObject from one place only (the scene traversal, called from one place in the shading
// loop): GLSL inlines every call, and each call site would be another copy of every surface's
// code to compile and to hold registers for.

// The nearest hit with tMin < t < tMax of the shape `object` names, the ray in its coordinates;
// with anyHit (shadow rays) any hit: meshes then stop at the first triangle they find.
bool intersectShape(uint object, Ray ray, float tMin, float tMax, bool anyHit, inout Hit hit) {
    switch (kindOf(object)) {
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
#if HAS_BOX
        case KIND_BOX: return intersectBox(object, ray, tMin, tMax, hit);
#endif
#if HAS_TORUS
        case KIND_TORUS: return intersectTorus(object, ray, tMin, tMax, hit);
#endif
#if HAS_CONE
        case KIND_CONE: return intersectCone(object, ray, tMin, tMax, hit);
#endif
#if HAS_DISC
        case KIND_DISC: return intersectDisc(object, ray, tMin, tMax, hit);
#endif
        default: return false;
    }
}

// The nearest hit of `object` (world coordinates), with hit.operand the object whose surface it
// is. A CSG asks its operands one query at a time (csg.glsl), from this one loop around the one
// call of intersectShape.
bool intersectObject(uint object, Ray ray, float tMin, float tMax, bool anyHit, inout Hit hit) {
    uint target = object;  // what the loop's query asks
    float from = tMin;
#if HAS_CSG
    const bool csg = objects[object].x == KIND_CSG;
    uint base = 0u, nodeCount = 0u, leafCount = 0u;
    uint leaf = 0u, sweep = 1u;  // the operand asked (in leaf order); the first not yet asked
    if (csg) {
        const uvec4 head = recordBits(object, 0u);
        base = head.x;
        nodeCount = head.y;
        leafCount = head.w;
        float t0 = tMin, t1 = tMax;
        if (!clipToBox(record(object, 1u).xyz, record(object, 2u).xyz, transformRay(objects[object].w, ray), t0, t1)) return false;
        csgLive = 0u;
        csgTaken[0] = 0;
        target = csgNode(base, csgLeaf(object, 0u)).z;
    }
#else
    const bool csg = false;
#endif
    while (true) {
        Hit h = hit;
        const bool found = intersectShape(target, transformRay(objects[target].w, ray), from, tMax, anyHit && !csg, h);
        if (!csg) {
            if (found) {
                hit = h;
                hit.operand = object;
            }
            return found;
        }
#if HAS_CSG
        if (found && csgTaken[leaf] < CSG_MAX_HITS) {
            csgLive |= 1u << leaf;
            csgT[leaf] = h.t;
            csgPart[leaf] = h.part;
        } else {
            csgLive &= ~(1u << leaf);
        }
        if (sweep < leafCount) {  // every operand's first hit, in leaf order
            leaf = sweep++;
            csgTaken[leaf] = 0;
            target = csgNode(base, csgLeaf(object, leaf)).z;
            from = tMin;
            continue;
        }
        // The nearest pending hit (the first in leaf order among equals) is the CSG's when it
        // lies on the boundary of the whole; else that operand is asked for its next.
        if (csgLive == 0u) return false;
        float tNearest = INF;
        for (uint k = 0u; k < leafCount; ++k)
            if ((csgLive & (1u << k)) != 0u && csgT[k] < tNearest) {
                tNearest = csgT[k];
                leaf = k;
            }
        const uint node = csgLeaf(object, leaf);
        target = csgNode(base, node).z;
        if (csgOnBoundary(base, nodeCount, node, ray.origin + tNearest * ray.dir, ray.origin)) {
            hit.t = tNearest;
            hit.part = csgPart[leaf];
            hit.operand = target;
            return true;
        }
        from = csgNextFrom(target, transformRay(objects[target].w, ray), tNearest);
        ++csgTaken[leaf];
#endif
    }
}

// v / |v|, or zero where v has no direction (a point without a tangent plane, shaded as unlit).
vec3 unitOrZero(vec3 v) {
    const float len = length(v);
    return len > 0.0 && !isinf(len) ? v / len : vec3(0.0);
}

// The surface of `object` at its hit point p (world coordinates): the unit geometric normal in
// world space; where the kind shades with another normal (a mesh's vertex normals), that one in
// `shadingNormal` and `smoothed` true; the spawn offset, raised to the kind's own where that is
// larger; the diffuse colour (the material's, or the surface's own at p) and the material.
void objectSurface(Hit hit, vec3 p, out vec3 normal, out vec3 shadingNormal, out bool smoothed, inout float offset,
                   out vec3 diffuse, out uint material) {
    const uint object = hit.operand;  // a CSG's: its operand, placed as a whole
    const uint at = objects[object].w;
    const vec3 q = transformPoint(at, p);
    material = objects[object].z;
    diffuse = materials[material].diffuseShininess.rgb;
    // The kind's own spawn offset, in its coordinates; a transformed object's float ray and hit
    // point are off by ulps of its own coordinates too.
    float own = at == NO_TRANSFORM ? 0.0 : RELATIVE_OFFSET * maxComponent(abs(q));
    vec3 n = vec3(0.0, 0.0, 1.0), s = vec3(0.0);
    smoothed = false;
    switch (kindOf(object)) {
#if HAS_PLANE
        case KIND_PLANE: n = normalPlane(object); break;
#endif
#if HAS_SPHERE
        case KIND_SPHERE: n = normalSphere(object, q); break;
#endif
#if HAS_CYLINDER
        case KIND_CYLINDER: n = normalCylinder(object, q, hit.part); break;
#endif
#if HAS_TRIANGLE
        case KIND_TRIANGLE: n = normalTriangle(object); break;
#endif
#if HAS_QUADRIC
        case KIND_QUADRIC: n = normalQuadric(object, q); break;
#endif
#if HAS_MESH
        case KIND_MESH: {
            float meshOffset;
            n = normalMesh(hit, q, meshOffset);
            own = max(own, meshOffset);
            smoothed = smoothNormalMesh(hit, s);
            break;
        }
#endif
#if HAS_BLOB
        case KIND_BLOB:
            shadeBlob(object, q, n, diffuse);
            own = max(own, spawnOffsetBlob(object));
            break;
#endif
#if HAS_IMPLICIT
        case KIND_IMPLICIT:
            n = normalImplicit(object, q);
            own = max(own, spawnOffsetImplicit(object));
            break;
#endif
#if HAS_BOX
        case KIND_BOX: n = normalBox(hit.part); break;
#endif
#if HAS_TORUS
        case KIND_TORUS: n = normalTorus(object, q); break;
#endif
#if HAS_CONE
        case KIND_CONE: n = normalCone(object, q, hit.part); break;
#endif
#if HAS_DISC
        case KIND_DISC: n = normalDisc(object); break;
#endif
        default: break;
    }
    if ((objects[object].x & KIND_FLIPPED) != 0u) n = -n;
    normal = unitOrZero(transformNormal(at, n));
    if (smoothed) {
        shadingNormal = unitOrZero(transformNormal(at, s));
        smoothed = shadingNormal != vec3(0.0);
    }
    offset = max(offset, own * transformStretch(at));
}
