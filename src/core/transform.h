// Affine maps in double, x -> linear x + offset, named destination-from-source as pbrt names them
// (worldFromObject), and an object's placement in the world (Transform): the one transform of
// every object of a scene, which the acceleration layer applies in one place (SceneAccel: rays
// into the object's space, hit details back into the world's).
#pragma once

#include <immintrin.h>

#include "core/aabb.h"
#include "core/ray.h"
#include "core/vec.h"

namespace raycast {

struct Affine {
    double linear[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Vec3   offset;

    Vec3 vector(const Vec3& v) const {
        return {linear[0][0] * v.x + linear[0][1] * v.y + linear[0][2] * v.z,
                linear[1][0] * v.x + linear[1][1] * v.y + linear[1][2] * v.z,
                linear[2][0] * v.x + linear[2][1] * v.y + linear[2][2] * v.z};
    }
    Vec3 point(const Vec3& p) const { return vector(p) + offset; }
    // linear^T v: maps object-space normals to world space when applied with objectFromWorld.
    Vec3 transposedVector(const Vec3& v) const {
        return {linear[0][0] * v.x + linear[1][0] * v.y + linear[2][0] * v.z,
                linear[0][1] * v.x + linear[1][1] * v.y + linear[2][1] * v.z,
                linear[0][2] * v.x + linear[1][2] * v.y + linear[2][2] * v.z};
    }
};

Affine inverse(const Affine& a);  // `a` must be invertible
Affine compose(const Affine& outer, const Affine& inner);  // outer after inner
bool isIdentity(const Affine& a);  // exactly the identity
// Scale, then rotate about x, then y, then z (degrees), then translate (the Mesh block's keys).
Affine scaleRotateTranslate(const Vec3& scale, const Vec3& rotateDegrees, const Vec3& translate);

// Where an object stands: worldFromObject, with its inverse and a bound on its stretch, computed
// once. Rays go into the object's space by objectFromWorld without renormalising the direction,
// so a hit's t is the same in both spaces; normals come back by the inverse transpose.
struct Transform {
    Affine worldFromObject;
    Affine objectFromWorld;
    double scale    = 0;     // Frobenius norm of worldFromObject's linear part: no length in the
                             // object stretches by more (a bound: sqrt 3 for the identity)
    bool   identity = true;  // worldFromObject is exactly the identity: rays, points and normals
                             // are used as they are (multiplying by it would change no finite value
                             // but the sign of a zero)
    bool   translation = false;  // objectFromWorld's linear part has a unit diagonal and zeros
                                 // elsewhere (a Translate alone): rays and points go to the object
                                 // by translated(), with the general product's bits
    // For a translation, objectFromWorld's zeros in lanes: row i's entries for coordinates i + 1
    // and i + 2 (mod 3), for a vector in lanes 0 to 2 (`next`, `last`) and in lanes 1 to 3
    // (`nextHigh`, `lastHigh`: a ray's direction loaded from its origin's z); its offset in lanes 0 to 2.
    double next[4] = {}, last[4] = {}, nextHigh[4] = {}, lastHigh[4] = {}, shift[4] = {};

    explicit Transform(const Affine& worldFromObject = {});

    Ray  rayToObject(const Ray& ray) const {
        if (identity) return ray;
        if (translation) return translated(ray);
        return {objectFromWorld.point(ray.origin), objectFromWorld.vector(ray.dir)};
    }
    Vec3 pointToObject(const Vec3& p) const {
        if (identity) return p;
        if (translation) {
            const __m256i xyz = _mm256_setr_epi64x(-1, -1, -1, 0);  // p's three lanes, nothing past it
            Vec3 out;
            const __m256d q = translatedLanesOf<0b11'00'10'01, 0b11'01'00'10>(_mm256_maskload_pd(&p.x, xyz), next, last);
            _mm256_maskstore_pd(&out.x, xyz, _mm256_add_pd(q, _mm256_loadu_pd(shift)));
            return out;
        }
        return objectFromWorld.point(p);
    }
    // objectFromWorld's product for a translation. The products by 1 are dropped, those by the
    // zeros kept: each is an exact zero, so row i's sum is v_i whenever v_i is finite and not zero,
    // and otherwise the zeros' signs (a zero sum is -0 only when all its terms are) and the NaN of
    // zero times an infinity decide it, in any order of the sum and with or without fused
    // multiply-adds. So the bits are the general product's (a NaN's payload aside), for a third
    // of the instructions (tests/translation_test.cpp).
    Ray translated(const Ray& ray) const {
        // The origin in lanes 0 to 2 (lane 3 holds the direction's x, unused); the direction in
        // lanes 1 to 3, loaded from the origin's z so that no load reads past the ray.
        const __m256d o = translatedLanesOf<0b11'00'10'01, 0b11'01'00'10>(_mm256_loadu_pd(&ray.origin.x), next, last);
        const __m256d d = translatedLanesOf<0b01'11'10'00, 0b10'01'11'00>(_mm256_loadu_pd(&ray.origin.z), nextHigh, lastHigh);
        Ray out;
        _mm256_storeu_pd(&out.origin.z, d);  // lane 0 is overwritten by the origin's z below
        const __m256d shifted = _mm256_add_pd(o, _mm256_loadu_pd(shift));
        _mm_storeu_pd(&out.origin.x, _mm256_castpd256_pd128(shifted));
        _mm_store_sd(&out.origin.z, _mm256_extractf128_pd(shifted, 1));
        return out;
    }
    // An object-space normal (of any length) in world space, not normalised.
    Vec3 normalToWorld(const Vec3& n) const { return identity ? n : objectFromWorld.transposedVector(n); }
    // An object-space unit normal in world space, unit length; the identity passes it through,
    // and zero stays zero (a point without a tangent plane, shaded as unlit).
    Vec3 unitNormalToWorld(const Vec3& n) const {
        if (identity) return n;
        const Vec3 world = objectFromWorld.transposedVector(n);
        const double len = length(world);
        return len > 0 ? world / len : Vec3{};
    }
    // The world box of the eight corners of an object-space box.
    Aabb boundsToWorld(const Aabb& box) const;

private:
    // v + (a * v's coordinates permuted by `toNext` + b * them permuted by `toLast`), lane by lane.
    template <int toNext, int toLast>
    static __m256d translatedLanesOf(__m256d v, const double (&a)[4], const double (&b)[4]) {
        const __m256d zeros = _mm256_add_pd(_mm256_mul_pd(_mm256_loadu_pd(a), _mm256_permute4x64_pd(v, toNext)),
                                            _mm256_mul_pd(_mm256_loadu_pd(b), _mm256_permute4x64_pd(v, toLast)));
        return _mm256_add_pd(v, zeros);
    }
};

}  // namespace raycast
