// Gaussian blob (the notes' "Gaussian blob surfaces"; Blinn 1982, "A Generalization of Algebraic
// Surface Drawing"): f(x) = sum_i a_i exp(-q_i(x)) - T = 0 with
// q_i(x) = (x - x_i)^2 / (2 sx_i^2) + (y - y_i)^2 / (2 sy_i^2) + (z - z_i)^2 / (2 sz_i^2).
// f >= 0 is the inside. Negative strengths a_i carve the surface.
//
// Each term is cut off where |a_i| exp(-q_i) < blobCutoff * T, i.e. outside the ellipsoid
// q_i < ln(|a_i| / (blobCutoff T)) (its support), so that a ray meets only the terms whose
// support it crosses, found with a BVH over the supports' boxes (the blob's inner structure, built
// by the acceleration layer: accel/blob_accel.h, which also answers its ray queries). The cut is
// continuous: inside its support a term is e - kappa^2 / e (e = a_i exp(-q_i), kappa = blobCutoff T),
// which falls to 0 at the boundary, so f has no jump there for the root finder to miss a zero in.
// f then differs from the uncut sum by at most blobCutoff T sum_i exp(-|q_i - ln(|a_i| / (blobCutoff T))|),
// and the surface moves by less than the root finder's tolerance (docs/implicit-surfaces.md, "Cut-off").
#pragma once

#include <span>
#include <vector>

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/shape.h"

namespace raycast {

inline constexpr double blobCutoff = 1e-9;  // a term counts where |a| exp(-q) >= blobCutoff * T

// Pieces of a ray narrower than this fraction of the blob's box diagonal are not subdivided
// further (geometry/root_isolation.h); roots are refined to the second fraction, still 6,400
// times finer than spawnOffset below. At 1e-12, refinement took 6.2 evaluations of f per ray
// on the 10,000-atom cluster, at 1e-9 2.1, for the same picture within one 8-bit code.
inline constexpr double blobMinWidth  = 1e-7;
inline constexpr double blobTolerance = 1e-9;

// One Gaussian as the scene describes it.
struct BlobTerm {
    Vec3   centre;                // (x_i, y_i, z_i)
    Vec3   sigma;                 // (sx, sy, sz), each > 0
    double strength = 1;          // a_i
    Colour colour   = {-1, -1, -1};  // for Colour = ByElement; negative: the material's diffuse
};

// The blob as plain data: the terms that count (the weaker ones are dropped), each with its
// support, and what every query needs of the whole.
struct Blob {
    double threshold   = 1;      // T > 0
    bool   byElement   = false;  // diffuse colour blended from the terms' colours
    bool   anyNegative = false;  // some a_i < 0 (disables the core-sphere window, accel/blob_accel.cpp)
    bool   isotropic   = true;   // every term has sx = sy = sz (molecules): the ray test needs no division
    std::vector<BlobTerm> terms;    // the terms kept
    std::vector<double>   cutoff;   // per kept term: q beyond which it is dropped, ln(|a_i| / (blobCutoff T))
    std::vector<Aabb>     support;  // per kept term: the box of its support, q < cutoff
    Aabb   box;                     // union of the supports
    double scale = 1;               // box diagonal, the length that tolerances are relative to
    double kappa = 0;               // blobCutoff * T: a term's value at its support's boundary
    double roundoff = 0;            // error bound of one cut term's value or slope as computed, relative to |a exp(-q)|
};

// A blob's terms are reached through their BVH (accel/blob_accel.h).
template <>
inline constexpr bool hasInnerStructure<Blob> = true;

// How far spawned rays start off the surface: 64 times the root finder's resolution (6.4e-6 of
// the box diagonal), so a shadow or reflection ray never finds the root it leaves, which shows as
// a dark speckle; 8 times still left two speckles on the caffeine molecule at 400 x 300.
inline double spawnOffset(const Blob& blob) { return 64 * blobMinWidth * blob.scale; }

// Terms weaker than blobCutoff * T everywhere are left out.
Blob makeBlob(std::span<const BlobTerm> terms, double threshold, bool byElement);

Aabb bounds(const Blob& blob);

}  // namespace raycast
