// Triangle meshes (src/geometry/mesh.cpp): the CPU's 8-wide BVH and its leaves of eight triangles
// (TrianglePack, src/geometry/watertight_triangle.h) read from the mesh heap as they are, the
// watertight ray/triangle test of Woop, Benthin and Wald (JCGT 2013) in float with its double
// fallback. The ray comes in the mesh's own coordinates (objects.glsl applies the instance's
// transform, as for every kind).
//
// The heap is an array of 16-byte words split over MESH_PAGES buffers of MESH_PAGE_WORDS words
// (src/gpu/gpu_scene.cpp), so that a mesh larger than one buffer's reach is split, not refused.
// Each array starts at a multiple of 240 words and a page holds a multiple of 240, so no node (16
// words) or pack (20 words) straddles two pages: a record's page is chosen once, by one switch
// around all of its loads (MESH_READ_PAGES). A switch per load made llvmpipe's compile of the
// kernel ten times longer.
// Instance record in shapeData: bits [node word, pack word, root, smooth]; bits [index scalar,
// normal scalar, texture coordinate scalar, textured].

layout(std430, binding = 8) readonly buffer MeshPage0 { uvec4 meshPage0[]; };
#if MESH_PAGES > 1
layout(std430, binding = 9) readonly buffer MeshPage1 { uvec4 meshPage1[]; };
#endif
#if MESH_PAGES > 2
layout(std430, binding = 10) readonly buffer MeshPage2 { uvec4 meshPage2[]; };
#endif
#if MESH_PAGES > 3
layout(std430, binding = 11) readonly buffer MeshPage3 { uvec4 meshPage3[]; };
#endif
#if MESH_PAGES > 4
layout(std430, binding = 12) readonly buffer MeshPage4 { uvec4 meshPage4[]; };
#endif
#if MESH_PAGES > 5
layout(std430, binding = 13) readonly buffer MeshPage5 { uvec4 meshPage5[]; };
#endif
#if MESH_PAGES > 6
layout(std430, binding = 14) readonly buffer MeshPage6 { uvec4 meshPage6[]; };
#endif
#if MESH_PAGES > 7
layout(std430, binding = 15) readonly buffer MeshPage7 { uvec4 meshPage7[]; };
#endif

// Runs MESH_READ(page buffer, word within it) for heap word `w`: MESH_READ is defined before each
// use and reads a whole record from the buffer it is given.
#if MESH_PAGES == 1
#define MESH_READ_PAGES(w) { MESH_READ(meshPage0, (w)) }
#elif MESH_PAGES == 2
#define MESH_READ_PAGES(w) { const uint page_ = (w) / MESH_PAGE_WORDS, local_ = (w) - page_ * MESH_PAGE_WORDS; \
    switch (page_) { case 0u: MESH_READ(meshPage0, local_) break; default: MESH_READ(meshPage1, local_) break; } }
#elif MESH_PAGES == 3
#define MESH_READ_PAGES(w) { const uint page_ = (w) / MESH_PAGE_WORDS, local_ = (w) - page_ * MESH_PAGE_WORDS; \
    switch (page_) { case 0u: MESH_READ(meshPage0, local_) break; case 1u: MESH_READ(meshPage1, local_) break; default: MESH_READ(meshPage2, local_) break; } }
#elif MESH_PAGES == 4
#define MESH_READ_PAGES(w) { const uint page_ = (w) / MESH_PAGE_WORDS, local_ = (w) - page_ * MESH_PAGE_WORDS; \
    switch (page_) { case 0u: MESH_READ(meshPage0, local_) break; case 1u: MESH_READ(meshPage1, local_) break; case 2u: MESH_READ(meshPage2, local_) break; default: MESH_READ(meshPage3, local_) break; } }
#elif MESH_PAGES == 5
#define MESH_READ_PAGES(w) { const uint page_ = (w) / MESH_PAGE_WORDS, local_ = (w) - page_ * MESH_PAGE_WORDS; \
    switch (page_) { case 0u: MESH_READ(meshPage0, local_) break; case 1u: MESH_READ(meshPage1, local_) break; case 2u: MESH_READ(meshPage2, local_) break; case 3u: MESH_READ(meshPage3, local_) break; default: MESH_READ(meshPage4, local_) break; } }
#elif MESH_PAGES == 6
#define MESH_READ_PAGES(w) { const uint page_ = (w) / MESH_PAGE_WORDS, local_ = (w) - page_ * MESH_PAGE_WORDS; \
    switch (page_) { case 0u: MESH_READ(meshPage0, local_) break; case 1u: MESH_READ(meshPage1, local_) break; case 2u: MESH_READ(meshPage2, local_) break; case 3u: MESH_READ(meshPage3, local_) break; case 4u: MESH_READ(meshPage4, local_) break; default: MESH_READ(meshPage5, local_) break; } }
#elif MESH_PAGES == 7
#define MESH_READ_PAGES(w) { const uint page_ = (w) / MESH_PAGE_WORDS, local_ = (w) - page_ * MESH_PAGE_WORDS; \
    switch (page_) { case 0u: MESH_READ(meshPage0, local_) break; case 1u: MESH_READ(meshPage1, local_) break; case 2u: MESH_READ(meshPage2, local_) break; case 3u: MESH_READ(meshPage3, local_) break; case 4u: MESH_READ(meshPage4, local_) break; case 5u: MESH_READ(meshPage5, local_) break; default: MESH_READ(meshPage6, local_) break; } }
#elif MESH_PAGES == 8
#define MESH_READ_PAGES(w) { const uint page_ = (w) / MESH_PAGE_WORDS, local_ = (w) - page_ * MESH_PAGE_WORDS; \
    switch (page_) { case 0u: MESH_READ(meshPage0, local_) break; case 1u: MESH_READ(meshPage1, local_) break; case 2u: MESH_READ(meshPage2, local_) break; case 3u: MESH_READ(meshPage3, local_) break; case 4u: MESH_READ(meshPage4, local_) break; case 5u: MESH_READ(meshPage5, local_) break; case 6u: MESH_READ(meshPage6, local_) break; default: MESH_READ(meshPage7, local_) break; } }
#endif

const uint MESH_LEAF_BIT = 0x80000000u;
const uint MESH_EMPTY = 0xffffffffu;
const uint NODE_WORDS = 16u, PACK_WORDS = 20u;

WideNode meshNode(uint nodeWord, uint node) {
    WideNode n;
#define MESH_READ(page, at) \
    for (uint k = 0u; k < 12u; ++k) n.bounds[k] = uintBitsToFloat(page[(at) + k]); \
    n.child[0] = page[(at) + 12u]; \
    n.child[1] = page[(at) + 13u];
    MESH_READ_PAGES(nodeWord + NODE_WORDS * node)
#undef MESH_READ
    return n;
}

// Child `slot`'s reference in node `node`.
uint meshChild(uint nodeWord, uint node, uint slot) {
    uint ref;
#define MESH_READ(page, at) ref = page[(at) + 12u + (slot >> 2)][slot & 3u];
    MESH_READ_PAGES(nodeWord + NODE_WORDS * node)
#undef MESH_READ
    return ref;
}

// Scalars (4 bytes) s, s + 1, s + 2 of the heap: a triangle's vertex indices, a vertex's normal.
// Every array starts at a multiple of 240 words (960 scalars, a multiple of 3), so no triple
// straddles two pages.
uvec3 meshTriple(uint s) {
    uvec3 x;
#define MESH_READ(page, at) \
    x = uvec3(page[at][s & 3u], page[((s + 1u) >> 2) - (s >> 2) + (at)][(s + 1u) & 3u], \
              page[((s + 2u) >> 2) - (s >> 2) + (at)][(s + 2u) & 3u]);
    MESH_READ_PAGES(s >> 2)
#undef MESH_READ
    return x;
}

// Scalars s and s + 1 of the heap: a vertex's texture coordinates. The array starts at a whole
// word and each pair at an even scalar, so a pair lies in one word.
vec2 meshPair(uint s) {
    uvec2 x;
#define MESH_READ(page, at) x = uvec2(page[at][s & 3u], page[at][(s & 3u) + 1u]);
    MESH_READ_PAGES(s >> 2)
#undef MESH_READ
    return uintBitsToFloat(x);
}

// The watertight test's per-ray part: the dominant axis kz, the two others (swapped when
// dir[kz] < 0 to keep the winding) and the shear.
struct TriangleRay {
    vec3  origin;
    ivec3 k;  // kx, ky, kz
    vec3  shear;  // sx, sy, sz
};

TriangleRay triangleRay(Ray r) {
    TriangleRay t;
    int kz = 0;
    if (abs(r.dir.y) > abs(r.dir[kz])) kz = 1;
    if (abs(r.dir.z) > abs(r.dir[kz])) kz = 2;
    int kx = kz == 2 ? 0 : kz + 1;
    int ky = kx == 2 ? 0 : kx + 1;
    if (r.dir[kz] < 0.0) {
        const int s = kx;
        kx = ky;
        ky = s;
    }
    t.origin = r.origin;
    t.k = ivec3(kx, ky, kz);
    t.shear = vec3(r.dir[kx] / r.dir[kz], r.dir[ky] / r.dir[kz], 1.0 / r.dir[kz]);
    return t;
}

// Half `side` of the pack at word `w` (lanes 4 side to 4 side + 3): coordinate `axis` of vertex k
// of the pack's lane l is the float v[k][axis][l], component l % 4 of word 2 (3 k + axis) + l / 4,
// so the half's nine words hold its four triangles' vertices; word 18 + side their indices. Nine
// loads for four triangles, where a load per coordinate read each word four times.
void packHalf(uint w, uint side, out uvec4 coordinates[9], out uvec4 ids) {
#define MESH_READ(page, at) \
    for (uint k = 0u; k < 9u; ++k) coordinates[k] = page[(at) + 2u * k + side]; \
    ids = page[(at) + 18u + side];
    MESH_READ_PAGES(w)
#undef MESH_READ
}

// Edge function a x b - a y b x with each product rounded on its own (no fused multiply-add:
// two triangles sharing an edge must compute exactly opposite values), recomputed in double when
// it rounds to zero (the paper's fallback).
float edgeFunction(float ax, float ay, float bx, float by) {
    precise float p0 = ax * by;
    precise float p1 = ay * bx;
    precise float e = p0 - p1;
    if (e == 0.0) e = float(double(ax) * double(by) - double(ay) * double(bx));
    return e;
}

// The watertight test of one triangle; on a hit with tMin < t < tMax returns t and the
// barycentric weights of vertices 1 and 2.
bool watertight(TriangleRay r, vec3 a, vec3 b, vec3 c, float tMin, float tMax, out float t, out float u, out float v) {
    t = u = v = 0.0;
    precise vec3 A = a - r.origin, B = b - r.origin, C = c - r.origin;
    precise float ax = A[r.k.x] - r.shear.x * A[r.k.z], ay = A[r.k.y] - r.shear.y * A[r.k.z];
    precise float bx = B[r.k.x] - r.shear.x * B[r.k.z], by = B[r.k.y] - r.shear.y * B[r.k.z];
    precise float cx = C[r.k.x] - r.shear.x * C[r.k.z], cy = C[r.k.y] - r.shear.y * C[r.k.z];
    const float U = edgeFunction(cx, cy, bx, by);  // C x B: the edge opposite A
    const float V = edgeFunction(ax, ay, cx, cy);
    const float W = edgeFunction(bx, by, ax, ay);
    if ((U < 0.0 || V < 0.0 || W < 0.0) && (U > 0.0 || V > 0.0 || W > 0.0)) return false;
    precise float det = U + V + W;
    if (det == 0.0) return false;
    precise float T = U * (r.shear.z * A[r.k.z]) + V * (r.shear.z * B[r.k.z]) + W * (r.shear.z * C[r.k.z]);
    const float sign = det < 0.0 ? -1.0 : 1.0;
    const float absDet = abs(det), signedT = T * sign;
    if (!(signedT > tMin * absDet && signedT < tMax * absDet)) return false;
    t = signedT / absDet;
    const float inverse = 1.0 / det;
    u = V * inverse;
    v = W * inverse;
    return true;
}

// The traversal for the nearest triangle (anyHit false) or any (shadow rays), in the mesh's
// coordinates. On a hit, hit.t, part (the triangle), slot, u and v are set.
bool traverseMesh(uint object, Ray local, float tMin, float tMax, bool anyHit, inout Hit hit) {
    const uvec4 words = recordBits(object, 0u);
    const uint nodeWord = words.x, packWord = words.y;
    uint ref = words.z;
    if (ref == MESH_EMPTY) return false;
    const WideRay wr = wideRay(local.origin, local.dir);
    const TriangleRay tr = triangleRay(local);
    uvec3 stack[MESH_STACK];
    int top = 0;
    bool found = false;
    float tFar = tMax;
    while (true) {
        if ((ref & MESH_LEAF_BIT) != 0u) {
            const uint pack = ref & ~MESH_LEAF_BIT;
            const uint w = packWord + PACK_WORDS * pack;
            uint previous = MESH_EMPTY;
            bool last = false;  // lanes past the pack's last triangle repeat it
            for (uint side = 0u; side < 2u && !last; ++side) {
                uvec4 v[9];
                uvec4 ids;
                packHalf(w, side, v, ids);
                for (uint l = 0u; l < 4u; ++l) {
                    const uint id = ids[l];
                    if (id == previous) {
                        last = true;
                        break;
                    }
                    previous = id;
                    const vec3 a = uintBitsToFloat(uvec3(v[0][l], v[1][l], v[2][l]));
                    const vec3 b = uintBitsToFloat(uvec3(v[3][l], v[4][l], v[5][l]));
                    const vec3 c = uintBitsToFloat(uvec3(v[6][l], v[7][l], v[8][l]));
                    float t, u, bv;
                    if (!watertight(tr, a, b, c, tMin, tFar, t, u, bv)) continue;
                    found = true;
                    if (anyHit) return true;
                    tFar = t;
                    hit.t = t;
                    hit.part = id;
                    hit.u = u;
                    hit.v = bv;
                    hit.face = vec4(cross(b - a, c - a), max(maxComponent(abs(a)), max(maxComponent(abs(b)), maxComponent(abs(c)))));
                }
            }
        } else {
            uint child;
            bool more;
            uvec3 pending;
            if (wideNearestChild(meshNode(nodeWord, ref), ref, wr, tMin, upperBound(tFar), child, more, pending)) {
                if (more) stack[top++] = pending;
                ref = child;
                continue;
            }
        }
        // The next pending child whose box starts before the (possibly lowered) end.
        bool next;
        uint node, slot;
        WIDE_NEXT_PENDING(stack, top, upperBound(tFar), next, node, slot)
        if (!next) break;
        ref = meshChild(nodeWord, node, slot);
    }
    return found;
}

bool intersectMesh(uint object, Ray ray, float tMin, float tMax, bool anyHit, inout Hit hit) {
    return traverseMesh(object, ray, tMin, tMax, anyHit, hit);
}

// The triangle's own normal (v1 - v0) x (v2 - v0) in the mesh's coordinates (transformed, then
// normalised once, by objects.glsl), and the spawn offset there: how far a spawned ray must start
// off the triangle's plane so that the float test cannot find the triangle again, 8 float ulps of
// the largest coordinate it rounds (the CPU's spawnOffset). p is in the mesh's coordinates.
vec3 normalMesh(Hit hit, vec3 p, out float offset) {
    offset = 9.5367432e-7 * max(maxComponent(abs(p)), hit.face.w);  // 2^-20
    return hit.face.xyz;
}

// The file's vertex normals interpolated with the barycentrics, when it has them; false (flat
// shading) otherwise, or where opposite normals cancel (objects.glsl checks it after the
// transform), in the mesh's coordinates.
bool smoothNormalMesh(Hit hit, out vec3 n) {
    n = vec3(0.0);
    const uvec4 words = recordBits(hit.object, 0u);
    if (words.w == 0u) return false;
    const uvec4 scalars = recordBits(hit.object, 1u);
    const uvec3 vertices = meshTriple(scalars.x + 3u * hit.part);
    vec3 sum = vec3(0.0);
    for (uint k = 0u; k < 3u; ++k) {
        const float weight = k == 0u ? 1.0 - hit.u - hit.v : (k == 1u ? hit.u : hit.v);
        sum += weight * uintBitsToFloat(meshTriple(scalars.y + 3u * vertices[k]));
    }
    n = sum;
    return true;
}

// The file's texture coordinates (OBJ vt, PLY u v) of the hit triangle's corners interpolated with
// the barycentrics, as the CPU's interpolatedTexcoords (src/geometry/mesh.cpp); false when the file
// has none (the planar map then).
bool texcoordsMesh(uint object, Hit hit, out vec2 uv) {
    uv = vec2(0.0);
    const uvec4 scalars = recordBits(object, 1u);
    if (scalars.w == 0u) return false;
    const uvec3 vertices = meshTriple(scalars.x + 3u * hit.part);
    const float w0 = 1.0 - hit.u - hit.v;
    const vec2 t0 = meshPair(scalars.z + 2u * vertices.x), t1 = meshPair(scalars.z + 2u * vertices.y),
               t2 = meshPair(scalars.z + 2u * vertices.z);
    uv = w0 * t0 + hit.u * t1 + hit.v * t2;
    return true;
}
