// A Gaussian blob's field along a ray (src/geometry/blob.cpp, which cites the methods):
//   f(t) = sum_i cut(a_i exp(-q_i(t))) - T,  q_i(t) = A_i (t - tv_i)^2 + qmin_i,
// each term inside its support q_i < cutoff_i cut off continuously, cut(e) = e - kappa^2 / e with
// kappa = blobCutoff T, so that it falls to 0 at the support's boundary: the CPU's cut-off rule,
// with its cut-off values, cores and kappa (laid out by src/gpu/scene_buffers.cpp). The terms a
// ray crosses are gathered from the blob's 8-wide BVH, nearest box first, into a list of at most
// BLOB_TERMS sorted by where their support starts; the window whose field the list holds exactly
// ends before the first support left out, and before the first core the ray enters when no
// strength is negative (f > 0 inside a core, so the first root lies before it). What lies beyond
// is searched by a further window. Unlike the CPU, which bounds the terms below 1e-2 T over a
// window once and keeps only the stronger ones per piece, every gathered term is bounded per
// piece and f is summed from the list: a float sum at a point of the ray (o + t v) and the sum
// over the list along t differed by more than 1e-3 T on a dense cluster, and the mixture lost
// surfaces (tests/gpu_surface_test.cpp).
//
// Terms in blobTerms: per slot (group * 4 + lane), [centre, cutoff] [falloff k, core]
// [strength, 2 sigma^2] [colour]. Record in shapeData: [T, byElement, anyNegative, isotropic]
// [scale, bits: first slot, first node, node count] [kappa].

layout(std430, binding = 6) readonly buffer BlobTerms { vec4 blobTerms[]; };
layout(std430, binding = 7) readonly buffer BlobNodes { uvec4 blobNodes[]; };

const uint BLOB_LEAF_BIT = 0x80000000u;
const int BLOB_GROUP_SHIFT = 28;
const uint BLOB_FIRST_MASK = (1u << 28) - 1u;
// The window ends this fraction of the core's half-width past the core's entry (and at least a
// few floats of t past it), so that f there is positive beyond rounding and the sign change is seen.
const float CORE_MARGIN = 1e-6;
const float EXP_MINUS_HALF = 0.60653065971263342;

// The gathered terms of the window, sorted by tIn: support (tIn, tOut), closest approach tv,
// A and coef = a exp(-qmin).
float termIn[BLOB_TERMS], termOut[BLOB_TERMS], termV[BLOB_TERMS], termA[BLOB_TERMS], termCoef[BLOB_TERMS];
int termCount;
float blobThreshold, blobKappa;

float cutTerm(float e) { return e - blobKappa * (blobKappa / e); }

WideNode blobNode(uint node) {
    WideNode n;
    const uint w = 16u * node;
    for (uint k = 0u; k < 12u; ++k) n.bounds[k] = uintBitsToFloat(blobNodes[w + k]);
    n.child[0] = blobNodes[w + 12u];
    n.child[1] = blobNodes[w + 13u];
    return n;
}

// Child `slot`'s reference in node `node` (the blob's first node included).
uint blobChild(uint node, uint slot) { return blobNodes[16u * node + 12u + (slot >> 2)][slot & 3u]; }

// The term slots [x, y) of a leaf reference: its first group and the count of its groups, four
// slots each.
uvec2 leafSlots(uint ref) {
    const uint first = ref & BLOB_FIRST_MASK;
    const uint groups = ((ref & ~BLOB_LEAF_BIT) >> BLOB_GROUP_SHIFT) + 1u;
    return uvec2(4u * first, 4u * (first + groups));
}

// Adds a term to the sorted list, or shortens the window when the list is full: every term whose
// support starts before windowEnd is in the list.
void addTerm(float tIn, float tOut, float tv, float A, float coef, inout float windowEnd) {
    if (tIn >= windowEnd) return;
    if (termCount == BLOB_TERMS) {
        if (tIn >= termIn[BLOB_TERMS - 1]) {
            windowEnd = tIn;
            return;
        }
        windowEnd = termIn[BLOB_TERMS - 1];  // the last one leaves
        --termCount;
    }
    int j = termCount++;
    while (j > 0 && termIn[j - 1] > tIn) {
        termIn[j] = termIn[j - 1];
        termOut[j] = termOut[j - 1];
        termV[j] = termV[j - 1];
        termA[j] = termA[j - 1];
        termCoef[j] = termCoef[j - 1];
        --j;
    }
    termIn[j] = tIn;
    termOut[j] = tOut;
    termV[j] = tv;
    termA[j] = A;
    termCoef[j] = coef;
}

// Gathers the terms whose supports the ray crosses within (tStart, windowEnd), lowering windowEnd
// as above; the BVH's boxes beyond it are never visited.
void gatherTerms(uint object, Ray ray, float tStart, inout float windowEnd) {
    const vec4 head = record(object, 0u);
    const uvec4 bases = recordBits(object, 1u);
    const uint termBase = bases.y, nodeBase = bases.z;
    const bool noNegative = head.z == 0.0, isotropic = head.w != 0.0;
    const float vv = dot(ray.dir, ray.dir), inverseVV = 1.0 / vv;
    termCount = 0;
    const WideRay wr = wideRay(ray.origin, ray.dir);
    uvec3 stack[BLOB_STACK];
    int top = 0;
    uint ref = 0u;
    while (true) {
        if ((ref & BLOB_LEAF_BIT) != 0u) {
            const uvec2 slots = leafSlots(ref);
            for (uint slot = slots.x; slot < slots.y; ++slot) {
                const uint s = 4u * (termBase + slot);
                const vec4 centreCutoff = blobTerms[s], falloffCore = blobTerms[s + 1u];
                if (!(centreCutoff.w > -INF)) continue;  // an unused lane
                const vec3 d = ray.origin - centreCutoff.xyz;
                float A, inverseA, tv;
                if (isotropic) {  // A = k |v|^2, tv = -(v . d) / |v|^2
                    A = falloffCore.x * vv;
                    inverseA = blobTerms[s + 2u].y * inverseVV;
                    tv = -dot(ray.dir, d) * inverseVV;
                } else {
                    const vec3 kv = falloffCore.xyz * ray.dir;
                    A = dot(kv, ray.dir);
                    inverseA = 1.0 / A;
                    tv = -dot(kv, d) * inverseA;
                }
                const vec3 e = d + tv * ray.dir;
                const float qMin = dot(falloffCore.xyz * e, e);
                if (!(qMin < centreCutoff.w)) continue;
                const float w = sqrt(max(centreCutoff.w - qMin, 0.0) * inverseA);
                if (!(tv + w > tStart && tv - w < windowEnd)) continue;
                addTerm(tv - w, tv + w, tv, A, blobTerms[s + 2u].x * exp(-qMin), windowEnd);
                if (noNegative && qMin < falloffCore.w) {
                    const float wCore = sqrt(max(falloffCore.w - qMin, 0.0) * inverseA);
                    const float entry = tv - wCore + max(CORE_MARGIN * wCore, 4.0 * ULP * abs(tv));
                    if (entry > tStart && entry < windowEnd) windowEnd = entry;
                }
            }
        } else {
            uint child;
            bool more;
            uvec3 pending;
            if (wideNearestChild(blobNode(nodeBase + ref), ref, wr, tStart, upperBound(windowEnd), child, more, pending)) {
                if (more) stack[top++] = pending;
                ref = child;
                continue;
            }
        }
        bool next;
        uint node, slot;
        WIDE_NEXT_PENDING(stack, top, upperBound(windowEnd), next, node, slot)
        if (!next) break;
        ref = blobChild(nodeBase + node, slot);
    }
    // Terms that start at or beyond the window's final end do not count in it.
    while (termCount > 0 && termIn[termCount - 1] >= windowEnd) --termCount;
}

// f and df/dt at t: the cut terms e - kappa^2 / e and their slopes -2 A u (e + kappa^2 / e).
vec2 blobAtT(float t) {
    float f = 0.0, df = 0.0;
    for (int k = 0; k < termCount && termIn[k] <= t; ++k) {
        if (t > termOut[k]) continue;
        const float d = t - termV[k];
        const float e = termCoef[k] * exp(-termA[k] * d * d), r = blobKappa * (blobKappa / e);
        f += e - r;
        df += -2.0 * termA[k] * d * (e + r);
    }
    return vec2(f - blobThreshold, df);
}

// Exact bounds per term over [a, b] (the CPU's RayFunction::range): (t - tv)^2 ranges over
// a known interval, e = coef exp(-A u) is monotone in it and cut(e) increasing in e; the slope
// -2 A u (e + kappa^2 / e) is bounded as a sum: -2 A u e by its values at the ends and its peaks
// at u = -+1 / sqrt(2 A), and -2 A u kappa^2 / e, monotone in u, by its end values. A support that
// covers part of [a, b] adds 0 to both ranges: the cut term is 0 at its boundary. Float
// rounding: each exponential exp(-x) is within 3 + 2 x ulp, its argument a few ulps of x, which
// exp turns into x times as many of the result, and the sums an ulp per term; the range is then
// made to hold f(a) and f(b) as returned.
RangeSample blobRangeSample(float a, float b) {
    float fLo = 0.0, fHi = 0.0, dLo = 0.0, dHi = 0.0, fa = 0.0, fb = 0.0;
    float errorF = 0.0, errorD = 0.0, magnitude = blobThreshold, slopes = 0.0;
    int n = 0;
    for (int k = 0; k < termCount && termIn[k] <= b; ++k) {
        const float lo = max(termIn[k], a), hi = min(termOut[k], b);
        if (!(lo <= hi)) continue;
        ++n;
        const float dl = lo - termV[k], dh = hi - termV[k], A = termA[k], coef = termCoef[k];
        const float el = coef * exp(-A * (dl * dl)), eh = coef * exp(-A * (dh * dh));
        const float rl = blobKappa * (blobKappa / el), rh = blobKappa * (blobKappa / eh);
        const float vl = el - rl, vh = eh - rh;
        const float gNear = dl > 0.0 ? vl : (dh < 0.0 ? vh : cutTerm(coef));
        const float gFar = dl * dl > dh * dh ? vl : vh;
        float gLo = min(gNear, gFar), gHi = max(gNear, gFar);
        const float twoA = 2.0 * A;
        const float hl = -twoA * dl * el, hh = -twoA * dh * eh;
        float dgLo = min(hl, hh), dgHi = max(hl, hh);
        const float root2A = sqrt(twoA);
        const float uPeak = 1.0 / root2A, peak = coef * root2A * EXP_MINUS_HALF;
        if (dl <= -uPeak && -uPeak <= dh) {
            dgLo = min(dgLo, peak);
            dgHi = max(dgHi, peak);
        }
        if (dl <= uPeak && uPeak <= dh) {
            dgLo = min(dgLo, -peak);
            dgHi = max(dgHi, -peak);
        }
        const float sl = -twoA * dl * rl, sh = -twoA * dh * rh;
        dgLo += min(sl, sh);
        dgHi += max(sl, sh);
        const bool coversA = lo <= a, coversB = hi >= b;
        if (!(coversA && coversB)) {
            gLo = min(gLo, 0.0);
            gHi = max(gHi, 0.0);
            dgLo = min(dgLo, 0.0);
            dgHi = max(dgHi, 0.0);
        }
        fLo += gLo;
        fHi += gHi;
        dLo += dgLo;
        dHi += dgHi;
        if (coversA) fa += vl;
        if (coversB) fb += vh;
        const float ulps = (8.0 + 6.0 * A * max(dl * dl, dh * dh)) * ULP;  // x is largest at the far end
        errorF += abs(coef) * ulps;
        errorD += max(abs(dgLo), abs(dgHi)) * (ulps + 4.0 * ULP);
        magnitude += abs(coef);
        slopes += max(abs(dgLo), abs(dgHi));
    }
    errorF += float(n + 2) * ULP * magnitude + TINY;
    errorD += float(n + 2) * ULP * slopes + TINY;
    const float ya = fa - blobThreshold, yb = fb - blobThreshold;
    vec2 f = vec2(fLo - blobThreshold - errorF, fHi - blobThreshold + errorF);
    f = vec2(min(f.x, min(ya, yb)), max(f.y, max(ya, yb)));  // the range holds the ends as returned
    return RangeSample(f, vec2(dLo - errorD, dHi + errorD), ya, yb, errorF);
}

#define RI_RANGE blobRangeSample
#define RI_AT blobAtT
#define RI_FIRST_ROOT blobFirstRoot
#define RI_REFINE blobRefineRoot
