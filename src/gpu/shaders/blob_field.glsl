// A Gaussian blob's field along a ray (src/geometry/blob.cpp, which cites the methods):
//   f(t) = sum_i cut(a_i exp(-q_i(t))) - T,  q_i(t) = A_i (t - tv_i)^2 + qmin_i,
// each term inside its support q_i < cutoff_i cut off continuously, cut(e) = e - kappa^2 / e with
// kappa = blobCutoff T, so that it falls to 0 at the support's boundary (the CPU's cut-off values
// and kappa, laid out by src/gpu/scene_buffers.cpp). The terms a ray crosses are gathered from
// the blob's 8-wide BVH, nearest box first. As on the CPU, the window's terms are in two parts:
// strong ones (reaching STRONG_SHARE T somewhere in the window, src/gpu/trace_program.h), kept in a list of at most
// BLOB_TERMS sorted by where their support starts and bounded exactly over each piece; weak ones,
// bounded once for the whole window and not kept: where their exact sum is needed (an end whose
// sign the bounds leave in doubt, the refinement), f is summed at the point from the BVH
// (blobFieldAt in blob.glsl). The window ends before the first strong support left out of a full
// list, and, when no strength is negative, before the first core the ray enters (f > 0 inside a
// core, so the first root lies before it). What lies beyond is searched by a further window.
//
// The gather runs twice per window: first to find the window (its end at the first core, where
// the supports begin and end), then to keep the strong terms and bound the weak ones against that
// window. A full list may shorten the window in the second run; a term weak in the longer window
// is weak in the shorter one too, and its bounds there hold over it.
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

// The window's strong terms, sorted by tIn: support (tIn, tOut), closest approach tv, A and
// coef = a exp(-qmin); and the bounds of the weak ones' sum and slope over the window.
float termIn[BLOB_TERMS], termOut[BLOB_TERMS], termV[BLOB_TERMS], termA[BLOB_TERMS], termCoef[BLOB_TERMS];
int termCount;
float weakLo, weakHi, weakSlope, weakError;
float blobThreshold, blobKappa;
uint blobObject;  // the blob whose root is sought, and the ray: for blobFieldAt
Ray blobRay;

float cutTerm(float e) { return e - blobKappa * (blobKappa / e); }

WideNode blobNode(uint node) {
    WideNode n;
    const uint w = 16u * node;
    for (uint k = 0u; k < 12u; ++k) n.bounds[k] = uintBitsToFloat(blobNodes[w + k]);
    n.child[0] = blobNodes[w + 12u];
    n.child[1] = blobNodes[w + 13u];
    return n;
}

// Adds a strong term to the sorted list, or shortens the window when the list is full: every
// strong term whose support starts before windowEnd is in the list.
void addStrong(float tIn, float tOut, float tv, float A, float coef, inout float windowEnd) {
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

// A weak term's share of the window's bounds (the CPU's RayTerms::assign): over [t0, t1] the cut
// term lies between 0 and its e at the window's point nearest tv, u from tv; its slope
// -2 A u (e + kappa^2 / e) is at most twice -2 A u e in size, whose largest size is
// |coef| sqrt(2 A) exp(-1/2) where the peak u = 1 / sqrt(2 A) lies in the window and 2 A u |e|
// at the nearest point otherwise.
void addWeak(float tv, float A, float coef, float t0, float t1) {
    const float u = max(max(t0 - tv, tv - t1), 0.0);
    const float twoAu2 = 2.0 * A * u * u;
    const float e = coef * exp(-0.5 * twoAu2);
    if (e < 0.0) weakLo += e;
    else weakHi += e;
    weakError += abs(e) * (8.0 + 3.0 * twoAu2) * ULP;  // exp(-x) and its argument, as in the range below
    weakSlope += 2.0 * (twoAu2 < 1.0 ? abs(coef) * sqrt(2.0 * A) * EXP_MINUS_HALF : 2.0 * A * u * abs(e));
}

// Visits the terms whose supports the ray crosses within (tStart, windowEnd), lowering windowEnd
// as above; the BVH's boxes beyond it are never visited. With `keep`, classifies them against
// the window [t0, t1], keeps the strong ones and bounds the weak ones; without, only finds where
// the supports begin (tFirst) and end (tLast). Returns whether any term was met.
bool gatherTerms(uint object, Ray ray, float tStart, bool keep, float t0, float t1, inout float windowEnd, out float tFirst,
                 out float tLast) {
    const vec4 head = record(object, 0u);
    const uvec4 bases = recordBits(object, 1u);
    const uint termBase = bases.y, nodeBase = bases.z;
    const bool noNegative = head.z == 0.0, isotropic = head.w != 0.0;
    const float vv = dot(ray.dir, ray.dir), inverseVV = 1.0 / vv;
    // |a| exp(-q) >= STRONG_SHARE T where q <= cutoff - strongDepth.
    const float strongDepth = log(STRONG_SHARE / BLOB_CUTOFF);
    termCount = 0;
    weakLo = weakHi = weakSlope = weakError = 0.0;
    tFirst = INF;
    tLast = -INF;
    const WideRay wr = wideRay(ray.origin, ray.dir);
    uvec3 stack[BLOB_STACK];
    int top = 0;
    uint ref = 0u;
    while (true) {
        if ((ref & BLOB_LEAF_BIT) != 0u) {
            const uint first = ref & BLOB_FIRST_MASK;
            const uint groups = ((ref & ~BLOB_LEAF_BIT) >> BLOB_GROUP_SHIFT) + 1u;
            for (uint slot = 4u * first; slot < 4u * (first + groups); ++slot) {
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
                const float coef = blobTerms[s + 2u].x * exp(-qMin);
                tFirst = min(tFirst, tv - w);
                tLast = max(tLast, tv + w);
                // Strong where A u^2 <= cutoff - strongDepth - qMin for some t of the window.
                const float u = max(max(t0 - tv, tv - t1), 0.0);
                if (keep) {
                    if (A * u * u <= centreCutoff.w - strongDepth - qMin) addStrong(tv - w, tv + w, tv, A, coef, windowEnd);
                    else addWeak(tv, A, coef, t0, t1);
                }
                if (noNegative && qMin < falloffCore.w) {
                    const float wCore = sqrt(max(falloffCore.w - qMin, 0.0) * inverseA);
                    const float entry = tv - wCore + max(CORE_MARGIN * wCore, 4.0 * ULP * abs(tv));
                    if (entry > tStart && entry < windowEnd) windowEnd = entry;
                }
            }
        } else {
            const WideNode n = blobNode(nodeBase + ref);
            float tNear[8];
            const uint mask = wideHits(n, wr, tStart, upperBound(windowEnd), tNear);
            uint order;
            const uint count = sortedSlots(mask, tNear, order);
            if (count > 0u) {
                if (count > 1u) stack[top++] = wideEntry(ref, order >> 3, count - 1u, tNear[(order >> 3) & 7u]);
                ref = nodeChild(n, int(order & 7u));
                continue;
            }
        }
        bool next = false;
        while (top > 0) {
            const uvec3 e = stack[top - 1];
            if (uintBitsToFloat(e.z) > upperBound(windowEnd)) {
                --top;
                continue;
            }
            const uint count = e.y >> 24, order = e.y & 0xffffffu;
            const uint slot = order & 7u;
            ref = blobNodes[16u * (nodeBase + e.x) + 12u + (slot >> 2)][slot & 3u];
            if (count == 1u) --top;
            else stack[top - 1].y = ((count - 1u) << 24) | (order >> 3);
            next = true;
            break;
        }
        if (!next) break;
    }
    // Strong terms that start at or beyond the window's final end do not count in it.
    while (termCount > 0 && termIn[termCount - 1] >= windowEnd) --termCount;
    return tFirst < INF;
}

// f and df/dt at t, every term summed exactly (blob.glsl).
vec2 blobFieldAt(uint object, vec3 p, vec3 v);
vec2 blobAtT(float t) { return blobFieldAt(blobObject, blobRay.origin + t * blobRay.dir, blobRay.dir); }

// Exact bounds per strong term over [a, b] (the CPU's RayFunction::range): (t - tv)^2 ranges over
// a known interval, e = coef exp(-A u) is monotone in it and cut(e) increasing in e; the slope
// -2 A u (e + kappa^2 / e) is bounded as a sum: -2 A u e by its values at the ends and its peaks
// at u = -+1 / sqrt(2 A), and -2 A u kappa^2 / e, monotone in u, by its end values. A support that
// covers part of [a, b] adds 0 to both ranges: the cut term is 0 at its boundary. The weak terms
// add their window's bounds. Float rounding: each exponential exp(-x) is within 3 + 2 x ulp, its
// argument a few ulps of x, which exp turns into x times as many of the result, and the sums an
// ulp per term; the range is then made to hold f(a) and f(b) as returned.
RangeSample blobRangeSample(float a, float b) {
    float fLo = 0.0, fHi = 0.0, dLo = 0.0, dHi = 0.0, fa = 0.0, fb = 0.0, sizeA = 0.0, sizeB = 0.0;
    float errorF = weakError, errorD = 0.0, errorA = weakError, errorB = weakError;
    float magnitude = blobThreshold + weakHi - weakLo, slopes = weakSlope;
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
        if (coversA) {
            fa += vl;
            sizeA += abs(el);
            errorA += abs(el) * (8.0 + 6.0 * A * dl * dl) * ULP;
        }
        if (coversB) {
            fb += vh;
            sizeB += abs(eh);
            errorB += abs(eh) * (8.0 + 6.0 * A * dh * dh) * ULP;
        }
        const float ulps = (8.0 + 6.0 * A * max(dl * dl, dh * dh)) * ULP;  // x is largest at the far end
        errorF += abs(coef) * ulps;
        errorD += max(abs(dgLo), abs(dgHi)) * (ulps + 4.0 * ULP);
        magnitude += abs(coef);
        slopes += max(abs(dgLo), abs(dgHi));
    }
    errorF += float(n + 4) * ULP * magnitude + TINY;
    errorD += float(n + 4) * ULP * slopes + TINY;
    // f at the ends: where the weak terms' bounds leave no doubt about its sign, the bound nearest
    // zero (which has that sign and underestimates |f|, as the clipping needs); else summed
    // exactly. Both pieces that share an end get the same value.
    float ya = 0.0, yb = 0.0;
    for (int end = 0; end < 2; ++end) {
        const float strong = end == 0 ? fa : fb;
        const float e = (end == 0 ? errorA : errorB) +
                        float(n + 4) * ULP * ((end == 0 ? sizeA : sizeB) + weakHi - weakLo + blobThreshold) + TINY;
        const float lo = strong + weakLo - blobThreshold - e, hi = strong + weakHi - blobThreshold + e;
        const float y = lo > 0.0 ? lo : (hi < 0.0 ? hi : blobAtT(end == 0 ? a : b).x);
        if (end == 0) ya = y;
        else yb = y;
    }
    vec2 f = vec2(fLo + weakLo - blobThreshold - errorF, fHi + weakHi - blobThreshold + errorF);
    f = vec2(min(f.x, min(ya, yb)), max(f.y, max(ya, yb)));  // the range holds the ends as returned
    return RangeSample(f, vec2(dLo - weakSlope - errorD, dHi + weakSlope + errorD), ya, yb);
}

#define RI_RANGE blobRangeSample
#define RI_AT blobAtT
#define RI_FIRST_ROOT blobFirstRoot
#define RI_REFINE blobRefineRoot
