// Ray-blob intersection through the term BVH, in three steps (docs/implicit-surfaces.md, "Blob").
//
// 1. Gather. Along the ray x(t) = o + t v each term is a_i exp(-q_i(t)) with q_i quadratic in t,
//    written q_i(t) = A_i (t - tv_i)^2 + qmin_i (A_i = sum_j k_j v_j^2, tv_i the closest
//    approach in the term's metric, qmin_i computed there directly rather than as the small
//    difference of large numbers). The term's support is the ray segment where
//    q_i(t) < cutoff_i; inside it the term is cut off continuously (cut() below). The BVH over
//    the supports' boxes visits them nearest first, and the terms of a leaf are tested four at
//    once.
// 2. Window. When no strength is negative, f >= cut(a_i exp(-q_i)) - T >= 0 inside term i's
//    core, so the first root lies before the first core the ray enters: the BVH's tMax is
//    lowered to that entry as soon as it is found, and terms beyond it are never visited. A ray
//    through a dense molecule thus meets the atoms near its first hit, not all the atoms behind
//    it, and the cost hardly grows with the atom count.
// 3. Roots. f over the window is searched by geometry/root_isolation.h with exact interval
//    bounds per term: over a piece [a, b], (t - tv)^2 ranges over a known interval, the cut
//    term is monotone in it, and its slope is bounded by its values at the piece's ends and the
//    Gaussian's peaks (RayFunction::range). The many weak terms that the small cut-off brings in
//    are bounded once per window instead (RayTerms). f is continuous and every bound encloses
//    it as computed, so no sign change is skipped: no crack between close atoms, no ray that
//    passes through the nearest surface.
#include "accel/blob_accel.h"

#include <immintrin.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>

#include "accel/record_columns.h"
#include "geometry/fast_exp.h"
#include "geometry/root_isolation.h"

namespace raycast {
namespace {

// Term i along one ray, as gathered.
struct RayTerm {
    double tIn, tOut;  // the support: q_i(t) < cutoff_i for tIn < t < tOut
    double tv;         // closest approach
    double A;          // q_i(t) = A (t - tv)^2 + qmin
    double qMin;       // the term's smallest q along the ray, at tv
    double strength;   // a_i; the evaluation loops take a_i exp(-qmin) (coefficient)
    std::uint32_t gathered, lane;  // the term is lane `lane` of the window's gathered group number `gathered`
    double strongReach;  // |a_i| exp(-q_i(t)) >= strongShare T where A (t - tv)^2 <= strongReach
};

// The terms at the last hit point an intersection found with a scratch, for the shading that
// follows: the gather has just found every term whose support holds the hit point, and finding
// them again in the BVH cost a noticeable part of a many-atom render (docs/speed.md). Keyed by
// the structure's build (not its address, which a later one may reuse), the blob and the exact
// point, so a stale entry is never used for another point.
struct HitTerms {
    std::uint64_t build = 0;  // InnerAccel<Blob>::build_; 0: none
    std::uint32_t blob = 0;
    Vec3 p;
    std::vector<std::pair<std::uint32_t, Int4>> groups;  // a group of BlobBvh::groups, and its lanes whose support holds p
};

// The window end is moved this fraction of the core's half-width past the core's entry, so
// that f there is positive beyond rounding error and the sign change is seen.
constexpr double coreMargin = 1e-6;

inline double sum(Double4 v) { return (v[0] + v[1]) + (v[2] + v[3]); }
inline Double4 sqrt4(Double4 v) { return (Double4)_mm256_sqrt_pd((__m256d)v); }
inline Double4 splat(double v) { return v + Double4{}; }
// Bit k set where lane k of a comparison's result is true.
inline unsigned lanes(Int4 mask) { return static_cast<unsigned>(_mm256_movemask_pd((__m256d)mask)); }
inline Double4 min4(Double4 a, Double4 b) { return a < b ? a : b; }
inline Double4 max4(Double4 a, Double4 b) { return a > b ? a : b; }
inline Double4 abs4(Double4 v) { return max4(v, -v); }

// a_i exp(-qmin), the term's peak along the ray, four terms at a time. Taken where the kept terms
// are packed in fours (TermArrays) rather than per group in the gather: most groups the gather
// tests keep only a lane or two, and the exponential per group computed four for each. Lane for
// lane it is the same arithmetic wherever it is taken, so the same bits.
inline Double4 coefficient(Double4 strength, Double4 qMin) { return strength * expNonPositive(-qMin); }

// A term e = a exp(-q) inside its support, cut off continuously: e - kappa^2 / e with
// kappa = blobCutoff T = |a| exp(-cutoff), which is 0 at the support's boundary |e| = kappa
// (docs/implicit-surfaces.md, "Cut-off").
template <class T>
inline T cut(T e, double kappa) { return e - kappa * (kappa / e); }

// Terms along one ray as structure of arrays in groups of four (Double4) for the evaluation
// loops; the last group is padded with terms whose support is empty.
struct TermArrays {
    std::vector<Double4> tIn, tOut, tv, A, coef;

    void assign(std::span<const RayTerm> terms) {
        const std::size_t groups = (terms.size() + 3) / 4, full = terms.size() / 4;
        for (auto* v : {&tIn, &tOut, &tv, &A, &coef}) v->resize(groups);
        // Four whole records at a time (record_columns.h), the last group lane by lane with its padding.
        static_assert(offsetof(RayTerm, tOut) == 8 && offsetof(RayTerm, tv) == 16 && offsetof(RayTerm, A) == 24 &&
                      offsetof(RayTerm, qMin) == 32 && offsetof(RayTerm, strength) == 40 && sizeof(RayTerm) == 64);
        for (std::size_t g = 0; g < full; ++g) {
            Double4 c[6];
            columnsOfFour(reinterpret_cast<const double*>(&terms[4 * g]), c);
            tIn[g] = c[0];
            tOut[g] = c[1];
            tv[g] = c[2];
            A[g] = c[3];
            coef[g] = coefficient(c[5], c[4]);
        }
        for (std::size_t g = full; g < groups; ++g) {
            Double4 qMin{}, strength{};
            for (std::size_t lane = 0; lane < 4; ++lane) {
                const std::size_t k = 4 * g + lane;
                const RayTerm c = k < terms.size() ? terms[k] : RayTerm{HUGE_VAL, -HUGE_VAL, 0, 0, 0, 0, 0, 0, 0};
                tIn[g][lane] = c.tIn;
                tOut[g][lane] = c.tOut;
                tv[g][lane] = c.tv;
                A[g][lane] = c.A;
                qMin[lane] = c.qMin;
                strength[lane] = c.strength;
            }
            coef[g] = coefficient(strength, qMin);
        }
    }

    // Adds the cut terms' values at t to f and their slopes to df. With `sorted` (by tIn) the
    // loop stops at the first group whose supports all start beyond t.
    template <bool sorted>
    void addAt(double t, double kappa, Double4& f, Double4& df) const {
        for (std::size_t k = 0; k < tIn.size() && (!sorted || tIn[k][0] <= t); ++k) {
            const Double4 d = t - tv[k];
            const Double4 e = coef[k] * expNonPositive(-A[k] * d * d);
            const Double4 r = kappa * (kappa / e);
            const auto inside = (tIn[k] <= t) & (t <= tOut[k]);
            f += inside ? e - r : Double4{};
            df += inside ? -2 * A[k] * d * (e + r) : Double4{};
        }
    }
};

// The gathered terms in two parts. Strong terms, which reach strongShare T somewhere in the
// window, sorted by tIn and bounded exactly over each piece; weak ones, which only the small
// cut-off brings in (most of a window's terms, each below strongShare T all over it), bounded
// once for the whole window and summed exactly only where a sign is in doubt and during
// refinement (RayFunction).
constexpr double strongShare = 1e-2;

struct RayTerms {
    TermArrays strong;
    std::vector<Double4> peak;              // a strong term's largest value, at t = tv: cut(coef)
    std::vector<Double4> uPeak, slopePeak;  // -2 A u e is extreme at u = t - tv = -+uPeak, where it is +-slopePeak
    TermArrays weak;
    double weakLo = 0, weakHi = 0;          // the weak terms' sum lies in [weakLo, weakHi] over the window
    double weakSlope = 0;                   // and its slope in [-weakSlope, weakSlope]

    void assign(std::vector<RayTerm>& terms, double kappa, double t0, double t1) {
        // How far tv lies outside the window [t0, t1].
        const auto outside = [&](const RayTerm& c) { return c.tv < t0 ? t0 - c.tv : c.tv > t1 ? c.tv - t1 : 0.0; };
        const auto weakBegin = std::partition(terms.begin(), terms.end(), [&](const RayTerm& c) {
            const double u = outside(c);
            return c.A * u * u <= c.strongReach;
        });
        std::sort(terms.begin(), weakBegin, [](const RayTerm& a, const RayTerm& b) { return a.tIn < b.tIn; });
        strong.assign({terms.begin(), weakBegin});
        weak.assign({weakBegin, terms.end()});
        const std::size_t groups = strong.tIn.size();
        for (auto* v : {&peak, &uPeak, &slopePeak}) v->resize(groups);
        // -2 A u coef exp(-A u^2) (u = t - tv) peaks at u = -+1 / sqrt(2 A) with the value
        // +-coef sqrt(2 A) exp(-1/2).
        constexpr double expMinusHalf = 0.60653065971263342;
        for (std::size_t k = 0; k < groups; ++k) {
            const Double4 root2A = sqrt4(2 * strong.A[k]);
            peak[k] = cut(strong.coef[k], kappa);
            uPeak[k] = 1 / root2A;
            slopePeak[k] = strong.coef[k] * root2A * expMinusHalf;
        }
        // Over the window a weak cut term lies between 0 and its e at the window's point nearest
        // tv, u from tv; inside its support, where kappa^2 / |e| <= |e|, its slope
        // -2 A u (e + kappa^2 / e) is at most twice -2 A u e in size, whose largest size over the
        // window is |coef| sqrt(2 A) exp(-1/2) where the peak u = 1 / sqrt(2 A) lies in it and
        // 2 A u |e| at the nearest point otherwise.
        Double4 lo{}, hi{}, slope{};
        for (std::size_t k = 0; k < weak.tIn.size(); ++k) {
            const Double4 u = max4(max4(t0 - weak.tv[k], weak.tv[k] - t1), Double4{});
            const Double4 twoAu2 = 2 * weak.A[k] * u * u;
            const Double4 e = weak.coef[k] * expNonPositive(-0.5 * twoAu2);
            lo += e < 0 ? e : Double4{};
            hi += e > 0 ? e : Double4{};
            const Double4 nearPeak = abs4(weak.coef[k]) * sqrt4(2 * weak.A[k]) * expMinusHalf;
            slope += 2 * (twoAu2 < 1 ? nearPeak : 2 * weak.A[k] * u * abs4(e));
        }
        weakLo = sum(lo);
        weakHi = sum(hi);
        weakSlope = sum(slope);
    }
};

struct RayFunction {
    const RayTerms& terms;
    double threshold;
    double kappa;  // blobCutoff T: the cut term e - kappa^2 / e is 0 where |e| = kappa
    double error;  // relative rounding error of a sum of cut terms as computed (Blob::roundoff and the additions)

    RayFunction(const RayTerms& t, const Blob& blob)
        : terms(t), threshold(blob.threshold), kappa(blob.kappa),
          // A lane sums up to one term per group, the four lanes are added in two more steps,
          // and the weak bounds and the threshold in two more.
          error(blob.roundoff + static_cast<double>(t.strong.tIn.size() + 5) * 0x1p-53) {}

    // Per strong term over [a, b] intersected with its support [lo, hi]: (t - tv)^2 ranges over
    // [uMin, uMax], e = coef exp(-A u) over [coef e^(-A uMax), coef e^(-A uMin)] (swapped for
    // coef < 0), and the cut term e - kappa^2 / e, increasing in e, over the cut values of those
    // ends. Its slope -2 A u (e + kappa^2 / e) is bounded as a sum: -2 A u e exactly, by its
    // values at lo and hi and its peaks where they lie within (the product of e's range and the
    // slope's, the bound before, was so loose that most windows had to be halved before a root
    // could be isolated), and -2 A u kappa^2 / e, monotone in u, by its values at lo and hi. A
    // support that covers only part of [a, b] adds 0 to both ranges: the term is 0 at its
    // support's boundary and beyond. The two exponentials at lo and hi give uMin's and uMax's
    // (uMin = 0 needs none) and the values at a and b besides. The weak terms add their bounds.
    //
    // Rounding: every bound is widened by the error bound of its sum (docs/implicit-surfaces.md,
    // "Rounding"), and f's range is made to hold f(a) and f(b) as returned (holdingEnds).
    RangeSample range(double a, double b) const {
        const TermArrays& s = terms.strong;
        Double4 fLo{}, fHi{}, dLo{}, dHi{}, fa{}, fb{}, sizeA{}, sizeB{}, size{}, slope{};
        for (std::size_t k = 0; k < s.tIn.size() && s.tIn[k][0] <= b; ++k) {
            const Double4 lo = max4(s.tIn[k], a + Double4{}), hi = min4(s.tOut[k], b + Double4{});
            const Double4 dl = lo - s.tv[k], dh = hi - s.tv[k];
            const Double4 el = s.coef[k] * expNonPositive(-s.A[k] * (dl * dl));
            const Double4 eh = s.coef[k] * expNonPositive(-s.A[k] * (dh * dh));
            const Double4 rl = kappa * (kappa / el), rh = kappa * (kappa / eh);  // kappa^2 / e
            const Double4 vl = el - rl, vh = eh - rh;                            // the cut term
            const Double4 gNear = dl > 0 ? vl : (dh < 0 ? vh : terms.peak[k]);
            const Double4 gFar = dl * dl > dh * dh ? vl : vh;
            Double4 gLo = min4(gNear, gFar), gHi = max4(gNear, gFar);
            const Double4 twoA = 2 * s.A[k];
            const Double4 hl = -twoA * dl * el, hh = -twoA * dh * eh;
            Double4 dgLo = min4(hl, hh), dgHi = max4(hl, hh);
            const Double4 up = terms.uPeak[k], peak = terms.slopePeak[k];
            const auto risingPeak = (dl <= -up) & (-up <= dh), fallingPeak = (dl <= up) & (up <= dh);
            dgLo = risingPeak ? min4(dgLo, peak) : dgLo;
            dgHi = risingPeak ? max4(dgHi, peak) : dgHi;
            dgLo = fallingPeak ? min4(dgLo, -peak) : dgLo;
            dgHi = fallingPeak ? max4(dgHi, -peak) : dgHi;
            const Double4 sl = -twoA * dl * rl, sh = -twoA * dh * rh;
            dgLo += min4(sl, sh);
            dgHi += max4(sl, sh);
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
            fa += valid & coversA ? vl : Double4{};
            fb += valid & coversB ? vh : Double4{};
            sizeA += valid & coversA ? abs4(el) : Double4{};
            sizeB += valid & coversB ? abs4(eh) : Double4{};
            size += valid ? abs4(s.coef[k]) : Double4{};
            slope += valid ? max4(dgHi, -dgLo) : Double4{};
        }
        const double weakSize = terms.weakHi - terms.weakLo;
        const double fError = error * (sum(size) + weakSize + threshold);
        const double dError = error * (sum(slope) + terms.weakSlope);
        const double ya = endValue(a, sum(fa), sum(sizeA)), yb = endValue(b, sum(fb), sum(sizeB));
        const Interval f{sum(fLo) + terms.weakLo - threshold - fError, sum(fHi) + terms.weakHi - threshold + fError};
        return {holdingEnds(f, ya, yb), Interval{sum(dLo) - terms.weakSlope - dError, sum(dHi) + terms.weakSlope + dError},
                ya, yb};
    }

    // f at an end t of a piece from the strong terms' sum there (of their e's magnitudes `size`): where
    // the weak terms' bounds leave no doubt about f's sign, the bound nearest zero, which has
    // that sign and underestimates |f|, as the clipping needs; otherwise f summed exactly. Both
    // pieces that share an end get the same value: it depends only on the terms covering t.
    double endValue(double t, double strongSum, double size) const {
        const double e = error * (size + terms.weakHi - terms.weakLo + threshold);
        const double lo = strongSum + terms.weakLo - threshold - e, hi = strongSum + terms.weakHi - threshold + e;
        if (lo > 0) return lo;
        if (hi < 0) return hi;
        Double4 f{}, df{};
        terms.weak.addAt<false>(t, kappa, f, df);
        return strongSum + sum(f) - threshold;
    }

    PointSample at(double t) const {
        Double4 f{}, df{};
        terms.strong.addAt<true>(t, kappa, f, df);
        terms.weak.addAt<false>(t, kappa, f, df);
        return {sum(f) - threshold, sum(df)};
    }
};

// Calls fn(group, q, in) for every group of terms that may hold p in its supports: q_i(p) per
// lane, and `in` true in the lanes whose support holds p.
template <class Fn>
void forEachGroupAt(const BlobBvh& blob, const Vec3& p, Fn&& fn) {
    blob.bvh.forEachAt(p, [&](std::uint32_t g) {
        const BlobTermGroup& t = blob.groups[g];
        const Double4 dx = p.x - t.cx, dy = p.y - t.cy, dz = p.z - t.cz;
        const Double4 q = t.kx * dx * dx + t.ky * dy * dy + t.kz * dz * dz;
        const Int4 in = q < t.cutoff;
        if (lanes(in)) fn(g, q, in);
    });
}

// Whether f(t) < 0 beyond any rounding, from the gathered terms whose support holds t: the sum
// as computed here is within (Blob::roundoff + n u) (sum |e| + T) of exact, and the root
// search's own value there (RayFunction::endValue) within its bound of the same size, so
// with twice that margin both see f(t) < 0.
bool surelyOutside(std::span<const RayTerm> terms, const Blob& blob, double t) {
    double f = -blob.threshold, size = blob.threshold;
    for (const RayTerm& c : terms) {
        if (!(c.tIn <= t && t <= c.tOut)) continue;
        const double d = t - c.tv, e = coefficient(splat(c.strength), splat(c.qMin))[0] * expNonPositive(-c.A * d * d);
        f += cut(e, blob.kappa);
        size += std::fabs(e);
    }
    const double error = blob.roundoff + static_cast<double>(terms.size() + 8) * 0x1p-53;
    return f + 2 * error * size < 0;
}

// The terms of `source` in the BVH's leaf order, four to a group, and the BVH.
BlobBvh buildBlobBvh(const Blob& source) {
    const double threshold = source.threshold;
    const bool byElement = source.byElement;
    const std::span<const double> cutoffs = source.cutoff;
    BlobBvh blob;
    blob.bvh = WideBvh(Bvh(source.support));
    // Inside term i's core, where e_i >= coreValue, its cut value e_i - kappa^2 / e_i >= T.
    const double coreValue = threshold * 0.5 * (1 + std::sqrt(1 + 4 * blobCutoff * blobCutoff));  // no T^2 to underflow
    const auto slots = blob.bvh.slots();
    blob.groups.resize(blob.bvh.groupCount());
    if (byElement) blob.colour.assign(slots.size(), Colour{-1, -1, -1});
    for (std::size_t slot = 0; slot < slots.size(); ++slot) {
        BlobTermGroup& g = blob.groups[slot / WideBvh::groupSize];
        const std::size_t lane = slot % WideBvh::groupSize;
        if (slots[slot] == WideBvh::noItem) {  // k = 1 keeps the unused lane's arithmetic finite
            g.kx[lane] = g.ky[lane] = g.kz[lane] = 1;
            g.cutoff[lane] = -INFINITY;
            continue;
        }
        const std::uint32_t k = slots[slot];
        const BlobTerm& term = source.terms[k];
        const Vec3 s = term.sigma;
        g.cx[lane] = term.centre.x;
        g.cy[lane] = term.centre.y;
        g.cz[lane] = term.centre.z;
        g.kx[lane] = 0.5 / (s.x * s.x);
        g.ky[lane] = 0.5 / (s.y * s.y);
        g.kz[lane] = 0.5 / (s.z * s.z);
        g.inverseK[lane] = 2 * s.x * s.x;
        g.cutoff[lane] = cutoffs[k];
        g.core[lane] = term.strength > coreValue ? std::log(term.strength / coreValue) : 0.0;
        g.strength[lane] = term.strength;
        if (byElement) blob.colour[slot] = term.colour;
    }
    return blob;
}

// A serial number per build, so that a scratch outliving its structure never takes another
// build's terms for its own (HitTerms).
std::atomic<std::uint64_t> builds{0};

}  // namespace

// The buffers of one thread's blob queries.
struct InnerAccel<Blob>::Scratch::Buffers {
    std::vector<RayTerm> terms;  // gathered along the ray
    std::vector<std::uint32_t> gathered;  // the groups that gave terms, in the order they did
    RayTerms soa;
    HitTerms lastHit;
};

void InnerAccel<Blob>::Scratch::destroy(Buffers* buffers) { delete buffers; }

InnerAccel<Blob>::InnerAccel(const Scene& scene) : build_(++builds) {
    blobs_.reserve(scene.blobs.size());
    for (const Blob& blob : scene.blobs) blobs_.push_back(buildBlobBvh(blob));
}

bool InnerAccel<Blob>::intersect(const Blob& blob, std::uint32_t index, const Ray& ray, double tMin, double tMax,
                                 SurfaceHit& hit, Scratch& scratch) const {
    return firstHit(blob, index, ray, tMin, tMax, &hit, scratch);
}

bool InnerAccel<Blob>::occluded(const Blob& blob, std::uint32_t index, const Ray& ray, double tMin, double tMax,
                                Scratch& scratch) const {
    return firstHit(blob, index, ray, tMin, tMax, nullptr, scratch);
}

bool InnerAccel<Blob>::firstHit(const Blob& blob, std::uint32_t index, const Ray& ray, double tMin, double tMax,
                                SurfaceHit* hit, Scratch& scratch) const {
    if (!scratch.buffers_) scratch.buffers_.reset(new Scratch::Buffers);
    Scratch::Buffers& buffers = *scratch.buffers_;
    std::vector<RayTerm>& terms = buffers.terms;
    std::vector<std::uint32_t>& gathered = buffers.gathered;
    RayTerms& soa = buffers.soa;
    const BlobBvh& structure = blobs_[index];
    const double scale = blob.scale / length(ray.dir);
    const Double4 ox = splat(ray.origin.x), oy = splat(ray.origin.y), oz = splat(ray.origin.z);
    const Double4 vx = splat(ray.dir.x), vy = splat(ray.dir.y), vz = splat(ray.dir.z);
    const double vv = lengthSquared(ray.dir), inverseVV = 1 / vv;
    // |a| exp(-q) >= strongShare T where q <= cutoff - ln(strongShare / blobCutoff).
    const double strongDepth = std::log(strongShare / blobCutoff);
    double tStart = tMin;
    // One pass suffices unless the ray starts inside the blob (see step 2); every further pass
    // starts beyond the previous window, so the loop ends.
    while (tStart < tMax) {
        terms.clear();
        gathered.clear();
        double tEnd = tMax;
        structure.bvh.gather(ray, tStart, tEnd, [&](std::uint32_t group, double& tFar) {
            const BlobTermGroup& g = structure.groups[group];
            const Double4 dx = ox - g.cx, dy = oy - g.cy, dz = oz - g.cz;
            Double4 A, tv, inverseA;
            if (blob.isotropic) {  // A = k |v|^2 and tv = -(v . d) / |v|^2: no division
                A = g.kx * vv;
                inverseA = g.inverseK * inverseVV;
                tv = -(vx * dx + vy * dy + vz * dz) * inverseVV;
            } else {
                const Double4 kvx = g.kx * vx, kvy = g.ky * vy, kvz = g.kz * vz;
                A = kvx * vx + kvy * vy + kvz * vz;
                inverseA = 1.0 / A;
                tv = -(kvx * dx + kvy * dy + kvz * dz) * inverseA;
            }
            const Double4 ex = dx + tv * vx, ey = dy + tv * vy, ez = dz + tv * vz;
            const Double4 qMin = g.kx * ex * ex + g.ky * ey * ey + g.kz * ez * ez;
            const Int4 crosses = qMin < g.cutoff;
            if (!lanes(crosses)) return;
            const Double4 w = sqrt4(max4(g.cutoff - qMin, Double4{}) * inverseA);
            const unsigned keep = lanes(crosses & (tv + w > tStart) & (tv - w < tFar));
            if (!keep) return;
            const Double4 strongReach = g.cutoff - strongDepth - qMin;
            const auto number = static_cast<std::uint32_t>(gathered.size());
            gathered.push_back(group);
            for (unsigned k = keep; k; k &= k - 1) {
                const auto lane = static_cast<std::uint32_t>(__builtin_ctz(k));
                terms.push_back({tv[lane] - w[lane], tv[lane] + w[lane], tv[lane], A[lane], qMin[lane], g.strength[lane],
                                 number, lane, strongReach[lane]});
            }
            if (blob.anyNegative) return;
            const unsigned cored = keep & lanes(qMin < g.core);
            if (!cored) return;
            const Double4 wCore = sqrt4(max4(g.core - qMin, Double4{}) * inverseA);
            const Double4 entry = tv - wCore + coreMargin * wCore;
            for (unsigned k = cored; k; k &= k - 1) {
                const int lane = __builtin_ctz(k);
                if (entry[lane] > tStart && entry[lane] < tFar) tFar = entry[lane];
            }
        });
        std::erase_if(terms, [&](const RayTerm& c) { return c.tIn >= tEnd; });
        if (terms.empty()) return false;
        double tFirst = HUGE_VAL, tLast = -HUGE_VAL;
        for (const RayTerm& c : terms) {
            tFirst = std::min(tFirst, c.tIn);
            tLast = std::max(tLast, c.tOut);
        }
        const double t0 = std::max(tStart, tFirst), t1 = std::min(tEnd, tLast);
        // A shadow ray whose window ends inside a core (f > 0 there, step 2) and begins outside
        // (f < 0 beyond rounding) has a root in between, which the root search would find: no
        // need to look for it.
        if (!hit && tEnd < tMax && t1 == tEnd && t0 < t1 && surelyOutside(terms, blob, t0)) return true;
        soa.assign(terms, blob.kappa, t0, t1);
        double t;
        if (t0 < t1 && firstRoot(RayFunction(soa, blob), t0, t1, blobMinWidth * scale,
                                 blobTolerance * scale, t) && t > tMin && t < tMax) {
            if (!hit) return true;
            hit->t = t;
            hit->part = 0;
            HitTerms& lastHit = buffers.lastHit;
            lastHit.build = build_;
            lastHit.blob = index;
            lastHit.p = ray.at(t);
            lastHit.groups.clear();
            for (const std::uint32_t group : gathered) lastHit.groups.push_back({group, Int4{}});
            for (const RayTerm& c : terms)
                if (c.tIn <= t && t <= c.tOut) lastHit.groups[c.gathered].second[c.lane] = -1;
            std::erase_if(lastHit.groups, [](const auto& g) { return !lanes(g.second); });
            return true;
        }
        if (tEnd >= tMax) return false;
        tStart = tEnd;
    }
    return false;
}

double InnerAccel<Blob>::field(const Blob& blob, std::uint32_t index, const Vec3& p) const {
    const BlobBvh& structure = blobs_[index];
    Double4 f{};
    forEachGroupAt(structure, p, [&](std::uint32_t g, Double4 q, Int4 in) {
        f += in ? cut(structure.groups[g].strength * expNonPositive(-q), blob.kappa) : Double4{};
    });
    return sum(f) - blob.threshold;
}

// grad f = sum_i (1 + kappa^2 / e_i^2) e_i (-2 k_i * (p - x_i)) with e_i = a_i exp(-q_i) and k_i
// the falloff per axis (the gradient of the cut term); the colour is the terms' colours weighted
// by e_i over the positive terms. Four terms at a time: a hit point lies in about a hundred
// supports.
BlobShading InnerAccel<Blob>::shadingAt(const Blob& blob, std::uint32_t index, const Vec3& p, const Colour& material,
                                        const Scratch* scratch) const {
    const BlobBvh& structure = blobs_[index];
    Double4 gx{}, gy{}, gz{};
    Colour blend;
    double weight = 0;
    const auto addGroup = [&](std::uint32_t group, Double4 q, Int4 in) {
        const BlobTermGroup& t = structure.groups[group];
        const Double4 w = t.strength * expNonPositive(-q), r = blob.kappa / w;
        const Double4 factor = in ? 2 * w * (1 + r * r) : Double4{};
        gx -= factor * t.kx * (p.x - t.cx);
        gy -= factor * t.ky * (p.y - t.cy);
        gz -= factor * t.kz * (p.z - t.cz);
        if (!blob.byElement) return;
        for (unsigned m = lanes(in & (w > 0)); m; m &= m - 1) {
            const auto lane = static_cast<std::uint32_t>(__builtin_ctz(m));
            const Colour& c = structure.colour[WideBvh::groupSize * group + lane];
            blend += w[lane] * (c.x < 0 ? material : c);
            weight += w[lane];
        }
    };
    const HitTerms* lastHit = scratch && scratch->buffers_ ? &scratch->buffers_->lastHit : nullptr;
    if (lastHit && lastHit->build == build_ && lastHit->blob == index && lastHit->p == p) {
        for (const auto& [group, mask] : lastHit->groups) {
            const BlobTermGroup& t = structure.groups[group];
            const Double4 dx = p.x - t.cx, dy = p.y - t.cy, dz = p.z - t.cz;
            const Double4 q = t.kx * dx * dx + t.ky * dy * dy + t.kz * dz * dz;
            addGroup(group, q, (q < t.cutoff) & mask);
        }
    } else {
        forEachGroupAt(structure, p, addGroup);
    }
    const Vec3 g{sum(gx), sum(gy), sum(gz)};
    const double len = length(g);
    return {len > 0 ? -g / len : Vec3{}, weight > 0 ? blend / weight : material};
}

SurfaceDetail InnerAccel<Blob>::surfaceAt(const Blob& blob, std::uint32_t index, const Vec3& p, const SurfaceHit&,
                                          const Colour& material, const Transform& worldFromObject,
                                          const Scratch& scratch) const {
    const BlobShading shading = shadingAt(blob, index, p, material, &scratch);
    SurfaceDetail d;
    d.normal = worldFromObject.unitNormalToWorld(shading.normal);
    d.shadingNormal = d.normal;
    d.offset = spawnOffset(blob) * (worldFromObject.identity ? 1 : worldFromObject.scale);
    d.diffuse = shading.diffuse;
    return d;
}

}  // namespace raycast
