// The 8-wide BVH nodes of the CPU's mesh and blob BVHs (src/accel/wide_node.h, wide_bvh.h),
// read as they are: eight children's boxes as rows lo x, hi x, lo y, hi y, lo z, hi z of eight
// floats, then eight child references; 256 bytes, 16 words. The traversals keep one stack entry
// per level (the CWBVH habit, Ylitie, Karras and Laine 2017): the node, the slots of its
// children still to visit in the order of their entry distances, and the nearest of those
// distances, below which none of them starts. The stack is as deep as the tree.

struct WideNode {
    vec4  bounds[12];  // row r, slot s: bounds[2 r + s / 4][s % 4]
    uvec4 child[2];    // slot s: child[s / 4][s % 4]
};

// Exit distances widened by 1 + 2 gamma(4) (Ize 2013, "Robust BVH Ray Traversal", as the CPU's
// traversals do), so that a box is never culled while the exact ray still meets it.
const float WIDE_ROBUST_SCALE = 1.0 + 2.0 * (4.0 * 5.9604645e-8 / (1.0 - 4.0 * 5.9604645e-8));

// A ray prepared for slab tests: which row each axis meets first (Williams et al. 2005), so that
// an empty slot (lo = +inf, hi = -inf) is always missed.
struct WideRay {
    vec3  origin;
    vec3  invDir;
    vec3  invDirFar;  // invDir widened for the exit planes
    ivec3 nearRow;
    ivec3 farRow;
};

WideRay wideRay(vec3 origin, vec3 dir) {
    WideRay r;
    r.origin = origin;
    r.invDir = safeInverse(dir);
    r.invDirFar = r.invDir * WIDE_ROBUST_SCALE;
    const ivec3 negative = ivec3(lessThan(r.invDir, vec3(0.0)));
    r.nearRow = ivec3(0, 2, 4) + negative;
    r.farRow = ivec3(1, 3, 5) - negative;
    return r;
}

float nodeBound(WideNode n, int row, int slot) { return n.bounds[2 * row + (slot >> 2)][slot & 3]; }
uint nodeChild(WideNode n, int slot) { return n.child[slot >> 2][slot & 3]; }

// Bit s set when the ray meets child s's box within [tMin, tMax]; entry distances in tNear.
uint wideHits(WideNode n, WideRay r, float tMin, float tMax, out float tNear[8]) {
    uint mask = 0u;
    for (int s = 0; s < 8; ++s) {
        float t0 = tMin, t1 = tMax;
        for (int a = 0; a < 3; ++a) {
            t0 = max(t0, (nodeBound(n, r.nearRow[a], s) - r.origin[a]) * r.invDir[a]);
            t1 = min(t1, (nodeBound(n, r.farRow[a], s) - r.origin[a]) * r.invDirFar[a]);
        }
        tNear[s] = t0;
        if (t0 <= t1) mask |= 1u << uint(s);
    }
    return mask;
}

// The hit slots ordered by entry distance, nearest first, 3 bits each from bit 0; returns their
// number.
uint sortedSlots(uint mask, float tNear[8], out uint order) {
    uint slots[8];
    uint count = 0u;
    for (int s = 0; s < 8; ++s) {
        if ((mask & (1u << uint(s))) == 0u) continue;
        uint j = count++;
        while (j > 0u && tNear[slots[j - 1u]] > tNear[s]) {
            slots[j] = slots[j - 1u];
            --j;
        }
        slots[j] = uint(s);
    }
    order = 0u;
    for (uint k = count; k > 0u; --k) order = (order << 3) | slots[k - 1u];
    return count;
}

// A stack entry: the node, the slots left (count in bits 24 up, slots 3 bits each from bit 0) and
// the entry distance of the nearest of them.
uvec3 wideEntry(uint node, uint order, uint count, float nearest) {
    return uvec3(node, (count << 24) | order, floatBitsToUint(nearest));
}

// One step down from inner node `node` (read as `n`): false when the ray meets none of its
// children's boxes within [tMin, tMax]; otherwise `child` is the nearest one's reference and,
// when `more`, `pending` the stack entry of the others.
bool wideNearestChild(WideNode n, uint node, WideRay r, float tMin, float tMax, out uint child, out bool more,
                      out uvec3 pending) {
    float tNear[8];
    uint order;
    const uint count = sortedSlots(wideHits(n, r, tMin, tMax, tNear), tNear, order);
    child = nodeChild(n, int(order & 7u));
    more = count > 1u;
    pending = wideEntry(node, order >> 3, count - 1u, tNear[(order >> 3) & 7u]);
    return count > 0u;
}

// Pops the next pending child from the traversal's `stack` of `top` entries: entries whose nearest
// child starts beyond `limit` are dropped whole; `found` says whether one is left, and `node`
// and `slot` name it (the caller reads the child's reference from its own buffer). A macro, as
// GLSL passes arrays to functions by copy.
#define WIDE_NEXT_PENDING(stack, top, limit, found, node, slot) \
    found = false; \
    while (top > 0) { \
        const uvec3 e_ = stack[top - 1]; \
        if (uintBitsToFloat(e_.z) > (limit)) { \
            --top; \
            continue; \
        } \
        const uint count_ = e_.y >> 24, order_ = e_.y & 0xffffffu; \
        node = e_.x; \
        slot = order_ & 7u; \
        if (count_ == 1u) --top; \
        else stack[top - 1].y = ((count_ - 1u) << 24) | (order_ >> 3); \
        found = true; \
        break; \
    }
