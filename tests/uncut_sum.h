// The reference for a blob's first root along a ray: the uncut Gaussian sum, every term with
// libm's exp, marched by brute force (the CPU's and the GPU's molecule-surface tests).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/ray.h"
#include "geometry/blob.h"

namespace raycast {

// g(t) = sum_i a_i exp(-(A_i (t - tv_i)^2 + qmin_i)) - T along `ray`, and L >= |g'| everywhere.
struct UncutSum {
    std::vector<double> tv, A, qMin, a;
    double threshold, lipschitz = 0;

    UncutSum(const std::vector<BlobTerm>& terms, double T, const Ray& ray) : threshold(T) {
        for (const BlobTerm& term : terms) {
            const Vec3 k{0.5 / (term.sigma.x * term.sigma.x), 0.5 / (term.sigma.y * term.sigma.y),
                         0.5 / (term.sigma.z * term.sigma.z)};
            const Vec3 d = ray.origin - term.centre;
            const double Ai = dot(k * ray.dir, ray.dir), tvi = -dot(k * ray.dir, d) / Ai;
            const Vec3 e = d + tvi * ray.dir;
            tv.push_back(tvi);
            A.push_back(Ai);
            qMin.push_back(dot(k * e, e));
            a.push_back(term.strength);
            lipschitz += std::fabs(term.strength) * std::exp(-qMin.back()) * std::sqrt(2 * Ai) * std::exp(-0.5);
        }
    }
    double operator()(double t) const {
        double f = 0;
        for (std::size_t i = 0; i < tv.size(); ++i) f += a[i] * std::exp(-(A[i] * (t - tv[i]) * (t - tv[i]) + qMin[i]));
        return f - threshold;
    }
};

// The first t in [t0, t1] where g turns >= 0, by marching with steps of at most h, longer only
// where |g| / L says g cannot reach 0 within the step (Hart 1996, "Sphere tracing"), then
// bisecting the step that holds the sign change.
inline bool marchFirstRoot(const UncutSum& g, double t0, double t1, double h, double& root) {
    double t = t0, value = g(t0);
    if (value >= 0) return false;  // the rays start outside
    while (t < t1) {
        const double step = std::max(h, -value / g.lipschitz);
        const double next = std::min(t + step, t1), nextValue = g(next);
        if (nextValue >= 0) {
            double lo = t, hi = next;
            for (int i = 0; i < 80; ++i) (g(0.5 * (lo + hi)) >= 0 ? hi : lo) = 0.5 * (lo + hi);
            root = hi;
            return true;
        }
        t = next;
        value = nextValue;
    }
    return false;
}

}  // namespace raycast
