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

#include "geometry/root_isolation.h"

namespace raycast {
namespace {

// Term i along one ray.
struct RayTerm {
    double tIn, tOut;  // the support: q_i(t) < cutoff_i for tIn < t < tOut
    double tv;         // closest approach
    double A;          // q_i(t) = A (t - tv)^2 + qmin
    double coef;       // a_i exp(-qmin)
};

// The window end is moved this fraction of the core's half-width past the core's entry, so
// that f there is positive beyond rounding error and the sign change is seen.
constexpr double coreMargin = 1e-6;

struct RayFunction {
    std::span<const RayTerm> terms;  // sorted by tIn
    double threshold;

    RangeSample range(double a, double b) const {
        Interval f{-threshold}, df{0.0};
        for (const RayTerm& c : terms) {
            if (c.tIn > b) break;
            if (c.tOut < a) continue;
            const double lo = std::max(a, c.tIn), hi = std::min(b, c.tOut);
            const double dl = lo - c.tv, dh = hi - c.tv;
            const double uMin = dl > 0 ? dl * dl : (dh < 0 ? dh * dh : 0.0);
            const double uMax = std::max(dl * dl, dh * dh);
            const double gNear = c.coef * std::exp(-c.A * uMin), gFar = c.coef * std::exp(-c.A * uMax);
            Interval g = c.coef > 0 ? Interval{gFar, gNear} : Interval{gNear, gFar};
            Interval dg = Interval{-2 * c.A * dh, -2 * c.A * dl} * g;
            if (lo > a || hi < b) {  // the term is zero on the rest of the piece
                g = hull(g, Interval{0.0});
                dg = hull(dg, Interval{0.0});
            }
            f += g;
            df += dg;
        }
        return {f, df};
    }

    PointSample at(double t) const {
        double f = -threshold, df = 0;
        for (const RayTerm& c : terms) {
            if (c.tIn > t) break;
            if (c.tOut < t) continue;
            const double d = t - c.tv;
            const double g = c.coef * std::exp(-c.A * d * d);
            f += g;
            df -= 2 * c.A * d * g;
        }
        return {f, df};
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
            const Vec3 d = p - blob.centre[i];
            const double q = dot(blob.falloff[i] * d, d);
            if (q < blob.cutoff[i]) fn(i, q);
        }
    }
}

}  // namespace

Blob makeBlob(std::span<const BlobTerm> terms, double threshold, bool byElement) {
    Blob blob;
    blob.threshold = threshold;
    blob.byElement = byElement;
    std::vector<Aabb> supports;
    for (const BlobTerm& term : terms) {
        const double cutoff = std::log(std::fabs(term.strength) / (blobCutoff * threshold));
        if (!(cutoff > 0)) continue;  // below the cut-off everywhere
        const Vec3 s = term.sigma;
        blob.centre.push_back(term.centre);
        blob.falloff.push_back({0.5 / (s.x * s.x), 0.5 / (s.y * s.y), 0.5 / (s.z * s.z)});
        blob.strength.push_back(term.strength);
        blob.cutoff.push_back(cutoff);
        blob.core.push_back(term.strength > threshold ? std::log(term.strength / threshold) : 0.0);
        if (byElement) blob.colour.push_back(term.colour);
        blob.anyNegative |= term.strength < 0;
        const Vec3 half = std::sqrt(2 * cutoff) * s;  // q = cutoff on the axes
        supports.push_back({term.centre - half, term.centre + half});
        blob.box.grow(supports.back());
    }
    blob.bvh = Bvh(supports);
    blob.scale = blob.box.empty() ? 1.0 : length(blob.box.extent());
    return blob;
}

Aabb bounds(const Blob& blob) { return blob.box; }

bool intersect(const Blob& blob, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    thread_local std::vector<RayTerm> terms;
    const double scale = blob.scale / length(ray.dir);
    double tStart = tMin;
    // One pass suffices unless the ray starts inside the blob (see step 2); every further pass
    // starts beyond the previous window, so the loop ends.
    while (tStart < tMax) {
        terms.clear();
        double tEnd = tMax;
        blob.bvh.intersect(ray, tStart, tEnd, [&](std::uint32_t i, double& tFar) {
            const Vec3 d = ray.origin - blob.centre[i];
            const Vec3 kv = blob.falloff[i] * ray.dir;
            const double A = dot(kv, ray.dir);
            const double tv = -dot(kv, d) / A;
            const Vec3 e = d + tv * ray.dir;
            const double qMin = dot(blob.falloff[i] * e, e);
            if (!(qMin < blob.cutoff[i])) return false;
            const double w = std::sqrt((blob.cutoff[i] - qMin) / A);
            if (tv + w <= tStart || tv - w >= tFar) return false;
            terms.push_back({tv - w, tv + w, tv, A, blob.strength[i] * std::exp(-qMin)});
            if (blob.anyNegative || !(qMin < blob.core[i])) return false;
            const double wCore = std::sqrt((blob.core[i] - qMin) / A);
            const double entry = tv - wCore + coreMargin * wCore;
            if (!(entry > tStart && entry < tFar)) return false;
            tFar = entry;
            return true;
        });
        std::erase_if(terms, [&](const RayTerm& c) { return c.tIn >= tEnd; });
        if (terms.empty()) return false;
        std::sort(terms.begin(), terms.end(), [](const RayTerm& a, const RayTerm& b) { return a.tIn < b.tIn; });
        double tLast = 0;
        for (const RayTerm& c : terms) tLast = std::max(tLast, c.tOut);
        const double t0 = std::max(tStart, terms.front().tIn), t1 = std::min(tEnd, tLast);
        double t;
        if (t0 < t1 && firstRoot(RayFunction{terms, blob.threshold}, t0, t1, blobMinWidth * scale,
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
    forEachTermAt(blob, p, [&](std::uint32_t i, double q) { f += blob.strength[i] * std::exp(-q); });
    return f;
}

// grad f = sum_i a_i exp(-q_i) (-2 k_i * (p - x_i)), k_i the falloff per axis.
Vec3 normalAt(const Blob& blob, const Vec3& p, const SurfaceHit&) {
    Vec3 g;
    forEachTermAt(blob, p, [&](std::uint32_t i, double q) {
        g -= (2 * blob.strength[i] * std::exp(-q)) * (blob.falloff[i] * (p - blob.centre[i]));
    });
    const double len = length(g);
    return len > 0 ? -g / len : Vec3{};
}

Colour diffuseAt(const Blob& blob, const Vec3& p, const Colour& material) {
    if (!blob.byElement) return material;
    Colour sum;
    double weight = 0;
    forEachTermAt(blob, p, [&](std::uint32_t i, double q) {
        if (blob.strength[i] <= 0) return;
        const double w = blob.strength[i] * std::exp(-q);
        const Colour& c = blob.colour[i];
        sum += w * (c.x < 0 ? material : c);
        weight += w;
    });
    return weight > 0 ? sum / weight : material;
}

}  // namespace raycast
