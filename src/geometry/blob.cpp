// Ray-blob intersection in three steps.
//
// 1. Gather. Along the ray x(t) = o + t v each term is a_i exp(-q_i(t)) with q_i quadratic in t,
//    written q_i(t) = A_i (t - tv_i)^2 + qmin_i (A_i = sum_j k_j v_j^2, tv_i the closest
//    approach in the term's metric, qmin_i computed there directly rather than as the small
//    difference of large numbers). The term's support is the ray segment where
//    q_i(t) < cutoff_i. The BVH over the supports' boxes visits them nearest first.
// 2. Window. When no strength is negative, f >= a_i exp(-q_i) - T >= 0 inside term i's core
//    (q_i <= ln(a_i / T)), so the first root lies before the first core the ray enters: the BVH's
//    tMax is lowered to that entry as soon as it is found, and terms beyond it are never
//    visited. A ray through a dense molecule thus meets the few atoms near its first hit,
//    not all the atoms behind it, and the cost hardly grows with the atom count.
// 3. Roots. f over the window is searched by geometry/root_isolation.h with exact interval
//    bounds per term: over a piece [a, b], (t - tv)^2 ranges over a known interval, exp(-A u)
//    is monotone in it, and the derivative -2 A (t - tv) a exp(-q) is bounded by the product of
//    the two ranges. No sign change is skipped, so two close atoms never leave a crack.
#include "geometry/blob.h"

#include <algorithm>
#include <cmath>

#include "geometry/fast_exp.h"
#include "geometry/root_isolation.h"

namespace raycast {
namespace {

// Term i along one ray, as gathered.
struct RayTerm {
    double tIn, tOut;  // the support: q_i(t) < cutoff_i for tIn < t < tOut
    double tv;         // closest approach
    double A;          // q_i(t) = A (t - tv)^2 + qmin
    double coef;       // a_i exp(-qmin)
};

// The window end is moved this fraction of the core's half-width past the core's entry, so
// that f there is positive beyond rounding error and the sign change is seen.
constexpr double coreMargin = 1e-6;

// The gathered terms sorted by tIn, as structure of arrays in groups of four (Double4) for the
// evaluation loops; the last group is padded with terms whose support is empty.
struct RayTerms {
    std::vector<Double4> tIn, tOut, tv, A, coef;

    void assign(std::vector<RayTerm>& terms) {
        std::sort(terms.begin(), terms.end(), [](const RayTerm& a, const RayTerm& b) { return a.tIn < b.tIn; });
        const std::size_t groups = (terms.size() + 3) / 4;
        for (auto* v : {&tIn, &tOut, &tv, &A, &coef}) v->resize(groups);
        for (std::size_t k = 0; k < groups * 4; ++k) {
            const bool real = k < terms.size();
            const RayTerm c = real ? terms[k] : RayTerm{HUGE_VAL, -HUGE_VAL, 0, 0, 0};
            tIn[k / 4][k % 4] = c.tIn;
            tOut[k / 4][k % 4] = c.tOut;
            tv[k / 4][k % 4] = c.tv;
            A[k / 4][k % 4] = c.A;
            coef[k / 4][k % 4] = c.coef;
        }
    }
};

inline double sum(Double4 v) { return (v[0] + v[1]) + (v[2] + v[3]); }
inline Double4 min4(Double4 a, Double4 b) { return a < b ? a : b; }
inline Double4 max4(Double4 a, Double4 b) { return a > b ? a : b; }

struct RayFunction {
    const RayTerms& terms;
    double threshold;

    // Per term over [a, b] intersected with its support [lo, hi]: (t - tv)^2 ranges over
    // [uMin, uMax], so g = coef exp(-A u) over [coef e^(-A uMax), coef e^(-A uMin)] (swapped for
    // coef < 0), and g' = -2 A (t - tv) g over the product of [-2 A dh, -2 A dl] and g's range.
    // A support that covers only part of [a, b] adds 0 to both ranges. The two exponentials at
    // lo and hi give uMin's and uMax's (uMin = 0 needs none) and f(a), f(b) besides.
    RangeSample range(double a, double b) const {
        Double4 fLo{}, fHi{}, dLo{}, dHi{}, fa{}, fb{};
        for (std::size_t k = 0; k < terms.tIn.size() && terms.tIn[k][0] <= b; ++k) {
            const Double4 lo = max4(terms.tIn[k], a + Double4{}), hi = min4(terms.tOut[k], b + Double4{});
            const Double4 dl = lo - terms.tv[k], dh = hi - terms.tv[k];
            const Double4 el = terms.coef[k] * expNonPositive(-terms.A[k] * (dl * dl));
            const Double4 eh = terms.coef[k] * expNonPositive(-terms.A[k] * (dh * dh));
            const Double4 gNear = dl > 0 ? el : (dh < 0 ? eh : terms.coef[k]);
            const Double4 gFar = dl * dl > dh * dh ? el : eh;
            Double4 gLo = min4(gNear, gFar), gHi = max4(gNear, gFar);
            const Double4 sLo = -2 * terms.A[k] * dh, sHi = -2 * terms.A[k] * dl;
            const Double4 p0 = sLo * gLo, p1 = sLo * gHi, p2 = sHi * gLo, p3 = sHi * gHi;
            Double4 dgLo = min4(min4(p0, p1), min4(p2, p3)), dgHi = max4(max4(p0, p1), max4(p2, p3));
            const auto coversA = lo <= a, coversB = hi >= b;
            const auto partial = ~(coversA & coversB);
            gLo = partial ? min4(gLo, Double4{}) : gLo;
            gHi = partial ? max4(gHi, Double4{}) : gHi;
            dgLo = partial ? min4(dgLo, Double4{}) : dgLo;
            dgHi = partial ? max4(dgHi, Double4{}) : dgHi;
            const auto valid = lo <= hi;
            fLo += valid ? gLo : Double4{};
            fHi += valid ? gHi : Double4{};
            dLo += valid ? dgLo : Double4{};
            dHi += valid ? dgHi : Double4{};
            fa += valid & coversA ? el : Double4{};
            fb += valid & coversB ? eh : Double4{};
        }
        return {Interval{sum(fLo) - threshold, sum(fHi) - threshold}, Interval{sum(dLo), sum(dHi)},
                sum(fa) - threshold, sum(fb) - threshold};
    }

    PointSample at(double t) const {
        Double4 f{}, df{};
        for (std::size_t k = 0; k < terms.tIn.size() && terms.tIn[k][0] <= t; ++k) {
            const Double4 d = t - terms.tv[k];
            const Double4 g = terms.coef[k] * expNonPositive(-terms.A[k] * d * d);
            const auto inside = (terms.tIn[k] <= t) & (t <= terms.tOut[k]);
            f += inside ? g : Double4{};
            df += inside ? -2 * terms.A[k] * d * g : Double4{};
        }
        return {sum(f) - threshold, sum(df)};
    }
};

// Calls fn(i, q) for every term whose support holds p, q being q_i(p).
template <class Fn>
void forEachTermAt(const Blob& blob, const Vec3& p, Fn&& fn) {
    const auto& nodes = blob.bvh.nodes();
    if (nodes.empty()) return;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode& node = nodes[stack[--top]];
        bool inside = true;
        for (int a = 0; a < 3; ++a) inside &= node.lo[a] <= p[a] && p[a] <= node.hi[a];
        if (!inside) continue;
        if (node.count == 0) {
            stack[top++] = node.offset;
            stack[top++] = node.offset + 1;
            continue;
        }
        for (std::uint32_t k = 0; k < node.count; ++k) {
            const std::uint32_t i = blob.bvh.primitives()[node.offset + k];
            const BlobTermShape& s = blob.shape[i];
            const Vec3 d = p - s.centre;
            const double q = dot(s.falloff * d, d);
            if (q < s.cutoff) fn(i, q);
        }
    }
}

}  // namespace

Blob makeBlob(std::span<const BlobTerm> terms, double threshold, bool byElement) {
    // The terms that count, with their supports' boxes.
    std::vector<std::uint32_t> kept;
    std::vector<Aabb> supports;
    for (std::uint32_t i = 0; i < terms.size(); ++i) {
        const double cutoff = std::log(std::fabs(terms[i].strength) / (blobCutoff * threshold));
        if (!(cutoff > 0)) continue;  // below the cut-off everywhere
        const Vec3 half = std::sqrt(2 * cutoff) * terms[i].sigma;  // q = cutoff on the axes
        kept.push_back(i);
        supports.push_back({terms[i].centre - half, terms[i].centre + half});
    }
    // Built twice: the first BVH's leaf order becomes the terms' order, and the second, over
    // the terms in that order, keeps each leaf's terms together in memory.
    const Bvh first(supports);
    std::vector<Aabb> ordered;
    Blob blob;
    blob.threshold = threshold;
    blob.byElement = byElement;
    for (std::uint32_t slot : first.primitives()) {
        const BlobTerm& term = terms[kept[slot]];
        const Vec3 s = term.sigma;
        const double cutoff = std::log(std::fabs(term.strength) / (blobCutoff * threshold));
        const double reach = std::sqrt(2 * cutoff) * maxComponent(s);
        blob.shape.push_back({term.centre, {0.5 / (s.x * s.x), 0.5 / (s.y * s.y), 0.5 / (s.z * s.z)}, cutoff, reach * reach});
        blob.strength.push_back(term.strength);
        blob.core.push_back(term.strength > threshold ? std::log(term.strength / threshold) : 0.0);
        if (byElement) blob.colour.push_back(term.colour);
        blob.anyNegative |= term.strength < 0;
        ordered.push_back(supports[slot]);
        blob.box.grow(ordered.back());
    }
    blob.bvh = Bvh(ordered);
    blob.scale = blob.box.empty() ? 1.0 : length(blob.box.extent());
    return blob;
}

Aabb bounds(const Blob& blob) { return blob.box; }

bool intersect(const Blob& blob, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    thread_local std::vector<RayTerm> terms;
    thread_local RayTerms soa;
    const double scale = blob.scale / length(ray.dir);
    const double vv = lengthSquared(ray.dir);
    double tStart = tMin;
    // One pass suffices unless the ray starts inside the blob (see step 2); every further pass
    // starts beyond the previous window, so the loop ends.
    while (tStart < tMax) {
        terms.clear();
        double tEnd = tMax;
        blob.bvh.intersect(ray, tStart, tEnd, [&](std::uint32_t i, double& tFar) {
            const BlobTermShape& s = blob.shape[i];
            const Vec3 d = ray.origin - s.centre;
            // The bounding sphere first: the squared distance of x_i from the line, times |v|^2.
            const double dv = dot(d, ray.dir);
            if (lengthSquared(d) * vv - dv * dv >= s.reach2 * vv) return false;
            const Vec3 kv = s.falloff * ray.dir;
            const double A = dot(kv, ray.dir);
            const double tv = -dot(kv, d) / A;
            const Vec3 e = d + tv * ray.dir;
            const double qMin = dot(s.falloff * e, e);
            if (!(qMin < s.cutoff)) return false;
            const double w = std::sqrt((s.cutoff - qMin) / A);
            if (tv + w <= tStart || tv - w >= tFar) return false;
            terms.push_back({tv - w, tv + w, tv, A, blob.strength[i] * expNonPositive(-qMin)});
            if (blob.anyNegative || !(qMin < blob.core[i])) return false;
            const double wCore = std::sqrt((blob.core[i] - qMin) / A);
            const double entry = tv - wCore + coreMargin * wCore;
            if (!(entry > tStart && entry < tFar)) return false;
            tFar = entry;
            return true;
        });
        std::erase_if(terms, [&](const RayTerm& c) { return c.tIn >= tEnd; });
        if (terms.empty()) return false;
        double tFirst = HUGE_VAL, tLast = -HUGE_VAL;
        for (const RayTerm& c : terms) {
            tFirst = std::min(tFirst, c.tIn);
            tLast = std::max(tLast, c.tOut);
        }
        soa.assign(terms);
        const double t0 = std::max(tStart, tFirst), t1 = std::min(tEnd, tLast);
        double t;
        if (t0 < t1 && firstRoot(RayFunction{soa, blob.threshold}, t0, t1, blobMinWidth * scale,
                                 blobTolerance * scale, t) && t > tMin && t < tMax) {
            hit.t = t;
            hit.part = 0;
            return true;
        }
        if (tEnd >= tMax) return false;
        tStart = tEnd;
    }
    return false;
}

double field(const Blob& blob, const Vec3& p) {
    double f = -blob.threshold;
    forEachTermAt(blob, p, [&](std::uint32_t i, double q) { f += blob.strength[i] * expNonPositive(-q); });
    return f;
}

// grad f = sum_i a_i exp(-q_i) (-2 k_i * (p - x_i)), k_i the falloff per axis; the colour is
// the terms' colours weighted by a_i exp(-q_i) over the positive terms.
BlobShading shadingAt(const Blob& blob, const Vec3& p, const Colour& material) {
    Vec3 g;
    Colour sum;
    double weight = 0;
    forEachTermAt(blob, p, [&](std::uint32_t i, double q) {
        const double w = blob.strength[i] * expNonPositive(-q);
        g -= (2 * w) * (blob.shape[i].falloff * (p - blob.shape[i].centre));
        if (!blob.byElement || w <= 0) return;
        const Colour& c = blob.colour[i];
        sum += w * (c.x < 0 ? material : c);
        weight += w;
    });
    const double len = length(g);
    return {len > 0 ? -g / len : Vec3{}, weight > 0 ? sum / weight : material};
}

Vec3 normalAt(const Blob& blob, const Vec3& p, const SurfaceHit&) { return shadingAt(blob, p, {}).normal; }

Colour diffuseAt(const Blob& blob, const Vec3& p, const Colour& material) {
    if (!blob.byElement) return material;
    return shadingAt(blob, p, material).diffuse;
}

}  // namespace raycast
