// Ray-blob intersection and shading (src/geometry/blob.cpp): windows of gathered terms
// (src/gpu/shaders/blob_field.glsl) searched by the root isolation; the normal -grad f, the
// ByElement colour and a CSG operand's signed distance from the terms whose supports hold the point.

bool intersectBlob(uint object, Ray ray, float tMin, float tMax, inout Hit hit) {
    const vec4 head = record(object, 0u), sizes = record(object, 1u);
    if (floatBitsToUint(sizes.w) == 0u) return false;  // no term is kept
    blobThreshold = head.x;
    blobKappa = record(object, 2u).x;
    const float scale = sizes.x / length(ray.dir);
    float tStart = tMin;
    // One window suffices unless the ray starts inside the blob or the list fills; each further
    // window starts where the last ended, which must move on.
    while (tStart < tMax) {
        float windowEnd = tMax;
        gatherTerms(object, ray, tStart, windowEnd);
        if (termCount == 0) return false;
        if (termCount == BLOB_TERMS && !(windowEnd > tStart)) {
            atomicOr(status, STATUS_BLOB_TERMS);  // more terms overlap at tStart than the list holds
            return false;
        }
        float tFirst = INF, tLast = -INF;
        for (int k = 0; k < termCount; ++k) {
            tFirst = min(tFirst, termIn[k]);
            tLast = max(tLast, termOut[k]);
        }
        const float t0 = max(tStart, tFirst), t1 = min(windowEnd, tLast);
        const float finest = 4.0 * ULP * max(abs(t0), abs(t1));
        float t;
        if (t0 < t1 && blobFirstRoot(t0, t1, max(BLOB_MIN_WIDTH * scale, finest), max(BLOB_TOLERANCE * scale, ULP * abs(t1)), t) &&
            t > tMin && t < tMax) {
            hit.t = t;
            hit.part = 0u;
            return true;
        }
        if (windowEnd >= tMax) return false;
        tStart = windowEnd;
    }
    return false;
}

// The cut terms at p, from the BVH's leaves whose boxes hold p: their sum sum_i cut(e_i), its
// gradient sum_i (1 + kappa^2 / e_i^2) e_i (-2 k_i * (p - x_i)) (e_i = a_i exp(-q_i), k_i the
// falloff per axis), and with ByElement the terms' colours weighted by e_i over the positive
// terms (a term without one gives `diffuse`) with the sum of the weights.
struct BlobPoint {
    float sum;
    vec3  gradient;
    vec3  colour;
    float weight;
};

BlobPoint blobAtPoint(uint object, vec3 p, vec3 diffuse) {
    const vec4 head = record(object, 0u);
    const bool colours = head.y != 0.0;
    const uvec4 bases = recordBits(object, 1u);
    const uint termBase = bases.y, nodeBase = bases.z;
    const float kappa = record(object, 2u).x;
    BlobPoint b = BlobPoint(0.0, vec3(0.0), vec3(0.0), 0.0);
    // A point query: every child whose box holds p; one stack entry per level (the node and the
    // mask of its children still to visit).
    uvec2 stack[BLOB_STACK];
    int top = 0;
    uint ref = 0u;
    while (true) {
        if ((ref & BLOB_LEAF_BIT) != 0u) {
            const uvec2 slots = leafSlots(ref);
            for (uint slot = slots.x; slot < slots.y; ++slot) {
                const uint s = 4u * (termBase + slot);
                const vec4 centreCutoff = blobTerms[s], falloffCore = blobTerms[s + 1u];
                const vec3 d = p - centreCutoff.xyz;
                const float q = dot(falloffCore.xyz * d, d);
                if (!(q < centreCutoff.w)) continue;
                const float w = blobTerms[s + 2u].x * exp(-q), r = kappa / w;
                b.sum += w - kappa * r;
                b.gradient -= (2.0 * w * (1.0 + r * r)) * (falloffCore.xyz * d);
                if (!colours || w <= 0.0) continue;
                const vec3 c = blobTerms[s + 3u].xyz;
                b.colour += w * (c.x < 0.0 ? diffuse : c);
                b.weight += w;
            }
        } else {
            const WideNode n = blobNode(nodeBase + ref);
            uint mask = 0u;
            for (int slot = 0; slot < 8; ++slot) {
                bool inside = true;
                for (int a = 0; a < 3; ++a) inside = inside && nodeBound(n, 2 * a, slot) <= p[a] && p[a] <= nodeBound(n, 2 * a + 1, slot);
                if (inside) mask |= 1u << uint(slot);
            }
            if (mask != 0u) {
                const int slot = findLSB(mask);
                mask &= mask - 1u;
                if (mask != 0u) stack[top++] = uvec2(ref, mask);
                ref = nodeChild(n, slot);
                continue;
            }
        }
        if (top == 0) break;
        const uvec2 e = stack[top - 1];
        const int slot = findLSB(e.y);
        const uint rest = e.y & (e.y - 1u);
        if (rest == 0u) --top;
        else stack[top - 1].y = rest;
        ref = blobChild(nodeBase + e.x, uint(slot));
    }
    return b;
}

// The outward normal -grad f / |grad f| (f grows inwards) and the ByElement colour at p.
void shadeBlob(uint object, vec3 p, out vec3 normal, inout vec3 diffuse) {
    const BlobPoint b = blobAtPoint(object, p, diffuse);
    if (b.weight > 0.0) diffuse = b.colour / b.weight;
    const float len = length(b.gradient);
    normal = len > 0.0 ? -b.gradient / len : vec3(0.0);
}

// The signed distance of a CSG operand (csg.glsl): -f / |grad f| with f = the sum - T, negative
// inside, as the CPU's solidDistanceOf (src/accel/shape_queries.h), with the gradient of the cut
// terms where the CPU takes central differences (they differ by the square of its step).
float solidDistanceBlob(uint object, vec3 q) {
    const BlobPoint b = blobAtPoint(object, q, vec3(0.0));
    const float f = b.sum - record(object, 0u).x, g = length(b.gradient);
    return g > 0.0 ? -f / g : -f * INF;
}

float spawnOffsetBlob(uint object) { return 64.0 * BLOB_MIN_WIDTH * record(object, 1u).x; }
