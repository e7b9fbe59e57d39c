// The optics of a dielectric interface (docs/scene-format.md, "Glass"): Snell's law, the exact
// unpolarised Fresnel reflectance and Beer's law. Plain functions of doubles, so that another
// backend can use them as they are.
#pragma once

#include <cmath>
#include <optional>

#include "core/vec.h"

namespace raycast {

// The refracted direction of the unit direction `v` at a surface with unit normal `n` facing
// the ray (dot(v, n) <= 0), for eta = n_incident / n_transmitted: Snell's law in vector form,
//   t = eta v + (eta cos_i - cos_t) n,  cos_i = -v.n,  cos_t = sqrt(1 - eta^2 (1 - cos_i^2)),
// a unit vector; nullopt on total internal reflection (eta^2 (1 - cos_i^2) > 1).
struct Refraction {
    Vec3   direction;
    double cosI, cosT;  // cosines of the angles of incidence and of transmission
};
inline std::optional<Refraction> refract(const Vec3& v, const Vec3& n, double eta) {
    const double cosI = std::min(1.0, std::max(0.0, -dot(v, n)));
    const double sin2T = eta * eta * (1 - cosI * cosI);
    if (sin2T > 1) return std::nullopt;
    const double cosT = std::sqrt(1 - sin2T);
    return Refraction{eta * v + (eta * cosI - cosT) * n, cosI, cosT};
}

// Reflectance of an unpolarised wave at a dielectric interface, from the Fresnel equations
// (Born and Wolf, Principles of Optics, 1.5.2), with eta = n_incident / n_transmitted:
//   r_s = (eta cos_i - cos_t) / (eta cos_i + cos_t),  r_p = (cos_i - eta cos_t) / (cos_i + eta cos_t),
//   F = (r_s^2 + r_p^2) / 2,
// which is ((n - 1) / (n + 1))^2 at normal incidence. At grazing incidence both are 1.
inline double fresnelReflectance(double cosI, double cosT, double eta) {
    const double s = (eta * cosI - cosT) / (eta * cosI + cosT);
    const double p = (cosI - eta * cosT) / (cosI + eta * cosT);
    const double f = 0.5 * (s * s + p * p);
    return std::isfinite(f) ? f : 1.0;  // cos_i = cos_t = 0 (grazing, eta = 1): 0/0
}

// Beer's law: what is left of light after a path of length s in a medium absorbing a per unit
// length (per channel).
inline Colour beerTransmittance(const Colour& a, double s) {
    return {std::exp(-a.x * s), std::exp(-a.y * s), std::exp(-a.z * s)};
}

}  // namespace raycast
