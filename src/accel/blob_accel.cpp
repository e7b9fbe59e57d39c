// Ray-blob intersection through the term BVH, in three steps (docs/implicit-surfaces.md, "Blob").
//
// 1. Gather. Along the ray x(t) = o + t v each term is a_i exp(-q_i(t)) with q_i quadratic in t,
//    written q_i(t) = A_i (t - tv_i)^2 + qmin_i (A_i = sum_j k_j v_j^2, tv_i the closest
//    approach in the term's metric, qmin_i computed there directly rather than as the small
//    difference of large numbers). The term's support is the ray segment where
//    q_i(t) < cutoff_i. The BVH over the supports' boxes visits them nearest first, and the
//    terms of a leaf are tested four at once.
// 2. Window. When no strength is negative, f >= a_i exp(-q_i) - T >= 0 inside term i's core
//    (q_i <= ln(a_i / T)), so the first root lies before the first core the ray enters: the BVH's
//    tMax is lowered to that entry as soon as it is found, and terms beyond it are never
//    visited. A ray through a dense molecule thus meets the few atoms near its first hit,
//    not all the atoms behind it, and the cost hardly grows with the atom count.
// 3. Roots. f over the window is searched by geometry/root_isolation.h with exact interval
//    bounds per term: over a piece [a, b], (t - tv)^2 ranges over a known interval, exp(-A u)
//    is monotone in it, and the derivative -2 A (t - tv) a exp(-q) is bounded by its values at
//    the piece's ends and its peaks (RayFunction::range). No sign change is skipped, so two close
//    atoms never leave a crack.
#include "accel/blob_accel.h"

#include <immintrin.h>

#include <algorithm>
#include <atomic>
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
    std::uint32_t slot;  // the term's slot in BlobBvh::groups (group * 4 + lane)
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
    std::vector<std::uint32_t> slots;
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

// The gathered terms sorted by tIn, as structure of arrays in groups of four (Double4) for the
// evaluation loops; the last group is padded with terms whose support is empty.
struct RayTerms {
    std::vector<Double4> tIn, tOut, tv, A, coef;
    std::vector<Double4> uPeak, slopePeak;  // g' is extreme at t - tv = -+uPeak, where it is +-slopePeak

    void assign(std::vector<RayTerm>& terms) {
        std::sort(terms.begin(), terms.end(), [](const RayTerm& a, const RayTerm& b) { return a.tIn < b.tIn; });
        const std::size_t groups = (terms.size() + 3) / 4;
        for (auto* v : {&tIn, &tOut, &tv, &A, &coef, &uPeak, &slopePeak}) v->resize(groups);
        for (std::size_t k = 0; k < groups * 4; ++k) {
            const bool real = k < terms.size();
            const RayTerm c = real ? terms[k] : RayTerm{HUGE_VAL, -HUGE_VAL, 0, 0, 0, 0};
            tIn[k / 4][k % 4] = c.tIn;
            tOut[k / 4][k % 4] = c.tOut;
            tv[k / 4][k % 4] = c.tv;
            A[k / 4][k % 4] = c.A;
            coef[k / 4][k % 4] = c.coef;
        }
        // g' = -2 A u coef exp(-A u^2) (u = t - tv) peaks at u = -+1 / sqrt(2 A) with the value
        // +-coef sqrt(2 A) exp(-1/2).
        for (std::size_t k = 0; k < groups; ++k) {
            const Double4 root2A = sqrt4(2 * A[k]);
            uPeak[k] = 1 / root2A;
            slopePeak[k] = coef[k] * root2A * 0.60653065971263342;  // exp(-1/2)
        }
    }
};

struct RayFunction {
    const RayTerms& terms;
    double threshold;

    // Per term over [a, b] intersected with its support [lo, hi]: (t - tv)^2 ranges over
    // [uMin, uMax], so g = coef exp(-A u) over [coef e^(-A uMax), coef e^(-A uMin)] (swapped for
    // coef < 0). g' is exact too: its values at lo and hi, and its peaks where they lie within
    // (the product of g's range and the slope's, the bound before, was so loose that most
    // windows had to be halved before a root could be isolated). A support that covers only part
    // of [a, b] adds 0 to both ranges. The two exponentials at lo and hi give uMin's and uMax's
    // (uMin = 0 needs none) and f(a), f(b) besides.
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
            const Double4 hl = -2 * terms.A[k] * dl * el, hh = -2 * terms.A[k] * dh * eh;
            Double4 dgLo = min4(hl, hh), dgHi = max4(hl, hh);
            const Double4 up = terms.uPeak[k], peak = terms.slopePeak[k];
            const auto risingPeak = (dl <= -up) & (-up <= dh), fallingPeak = (dl <= up) & (up <= dh);
            dgLo = risingPeak ? min4(dgLo, peak) : dgLo;
            dgHi = risingPeak ? max4(dgHi, peak) : dgHi;
            dgLo = fallingPeak ? min4(dgLo, -peak) : dgLo;
            dgHi = fallingPeak ? max4(dgHi, -peak) : dgHi;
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

// The terms of `source` in the BVH's leaf order, four to a group, and the BVH.
BlobBvh buildBlobBvh(const Blob& source) {
    const double threshold = source.threshold;
    const bool byElement = source.byElement;
    const std::span<const double> cutoffs = source.cutoff;
    BlobBvh blob;
    blob.bvh = WideBvh(Bvh(source.support));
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
        g.core[lane] = term.strength > threshold ? std::log(term.strength / threshold) : 0.0;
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
    if (!scratch.buffers_) scratch.buffers_.reset(new Scratch::Buffers);
    Scratch::Buffers& buffers = *scratch.buffers_;
    std::vector<RayTerm>& terms = buffers.terms;
    RayTerms& soa = buffers.soa;
    const BlobBvh& structure = blobs_[index];
    const double scale = blob.scale / length(ray.dir);
    const Double4 ox = splat(ray.origin.x), oy = splat(ray.origin.y), oz = splat(ray.origin.z);
    const Double4 vx = splat(ray.dir.x), vy = splat(ray.dir.y), vz = splat(ray.dir.z);
    const double vv = lengthSquared(ray.dir), inverseVV = 1 / vv;
    double tStart = tMin;
    // One pass suffices unless the ray starts inside the blob (see step 2); every further pass
    // starts beyond the previous window, so the loop ends.
    while (tStart < tMax) {
        terms.clear();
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
            const Double4 coef = g.strength * expNonPositive(-qMin);
            for (unsigned k = keep; k; k &= k - 1) {
                const int lane = __builtin_ctz(k);
                terms.push_back({tv[lane] - w[lane], tv[lane] + w[lane], tv[lane], A[lane], coef[lane],
                                 WideBvh::groupSize * group + static_cast<std::uint32_t>(lane)});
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
        soa.assign(terms);
        const double t0 = std::max(tStart, tFirst), t1 = std::min(tEnd, tLast);
        double t;
        if (t0 < t1 && firstRoot(RayFunction{soa, blob.threshold}, t0, t1, blobMinWidth * scale,
                                 blobTolerance * scale, t) && t > tMin && t < tMax) {
            hit.t = t;
            hit.part = 0;
            HitTerms& lastHit = buffers.lastHit;
            lastHit.build = build_;
            lastHit.blob = index;
            lastHit.p = ray.at(t);
            lastHit.slots.clear();
            for (const RayTerm& c : terms)
                if (c.tIn <= t && t <= c.tOut) lastHit.slots.push_back(c.slot);
            return true;
        }
        if (tEnd >= tMax) return false;
        tStart = tEnd;
    }
    return false;
}

bool InnerAccel<Blob>::occluded(const Blob& blob, std::uint32_t index, const Ray& ray, double tMin, double tMax,
                                Scratch& scratch) const {
    SurfaceHit ignored;
    return intersect(blob, index, ray, tMin, tMax, ignored, scratch);
}

double InnerAccel<Blob>::field(const Blob& blob, std::uint32_t index, const Vec3& p) const {
    const BlobBvh& structure = blobs_[index];
    Double4 f{};
    forEachGroupAt(structure, p, [&](std::uint32_t g, Double4 q, Int4 in) {
        f += in ? structure.groups[g].strength * expNonPositive(-q) : Double4{};
    });
    return sum(f) - blob.threshold;
}

// grad f = sum_i a_i exp(-q_i) (-2 k_i * (p - x_i)), k_i the falloff per axis; the colour is
// the terms' colours weighted by a_i exp(-q_i) over the positive terms.
BlobShading InnerAccel<Blob>::shadingAt(const Blob& blob, std::uint32_t index, const Vec3& p, const Colour& material,
                                        const Scratch* scratch) const {
    const BlobBvh& structure = blobs_[index];
    Vec3 g;
    Colour sum;
    double weight = 0;
    const auto add = [&](std::uint32_t slot, double q) {
        const BlobTermGroup& t = structure.groups[slot / WideBvh::groupSize];
        const std::uint32_t lane = slot % WideBvh::groupSize;
        const double w = t.strength[lane] * expNonPositive(-q);
        g -= (2 * w) * (Vec3{t.kx[lane], t.ky[lane], t.kz[lane]} * (p - Vec3{t.cx[lane], t.cy[lane], t.cz[lane]}));
        if (!blob.byElement || w <= 0) return;
        const Colour& c = structure.colour[slot];
        sum += w * (c.x < 0 ? material : c);
        weight += w;
    };
    const HitTerms* lastHit = scratch && scratch->buffers_ ? &scratch->buffers_->lastHit : nullptr;
    if (lastHit && lastHit->build == build_ && lastHit->blob == index && lastHit->p == p) {
        for (const std::uint32_t slot : lastHit->slots) {
            const BlobTermGroup& t = structure.groups[slot / WideBvh::groupSize];
            const std::uint32_t lane = slot % WideBvh::groupSize;
            const Vec3 d = p - Vec3{t.cx[lane], t.cy[lane], t.cz[lane]};
            const double q = dot(Vec3{t.kx[lane], t.ky[lane], t.kz[lane]} * d, d);
            if (q < t.cutoff[lane]) add(slot, q);
        }
    } else {
        forEachGroupAt(structure, p, [&](std::uint32_t group, Double4 q, Int4 in) {
            for (unsigned m = lanes(in); m; m &= m - 1) {
                const auto lane = static_cast<std::uint32_t>(__builtin_ctz(m));
                add(WideBvh::groupSize * group + lane, q[lane]);
            }
        });
    }
    const double len = length(g);
    return {len > 0 ? -g / len : Vec3{}, weight > 0 ? sum / weight : material};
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
