// The pyramid of rays from one eye through a rectangle of the image plane: a tile's primary
// rays. The BVH is traversed once with it per tile (Reshetov, Soupikov and Hurley 2005,
// "Multi-level ray tracing algorithm", entry-point search) so that each of the tile's rays can
// start below the root, or not be traced at all when nothing lies in the pyramid.
#pragma once

#include <immintrin.h>

#include <cmath>

#include "core/vec.h"

namespace raycast {

class Frustum {
public:
    // `corners` are four points of the image plane in order around the rectangle, `forward` the
    // viewing direction (every ray of the bundle has a positive component along it).
    Frustum(const Vec3& eye, const Vec3 (&corners)[4], const Vec3& forward) : eye_(eye) {
        Vec3 inside{};
        for (const Vec3& c : corners) inside += 0.25 * (c - eye);
        for (int i = 0; i < 4; ++i) {
            Vec3 n = cross(corners[i] - eye, corners[(i + 1) % 4] - eye);
            if (dot(n, inside) > 0) n = -n;  // outward
            planes_[i] = normalize(n);
        }
        planes_[4] = -normalize(forward);  // behind the eye
    }

    // False only when the box lies wholly outside one of the planes by more than the angle
    // `margin` seen from the eye: far beyond the rounding of any ray computed in the rectangle
    // (~1e-16 relative) and of the primitive tests, so a ray of the bundle can hit nothing in
    // such a box, and skipping the box changes no pixel.
    bool mayOverlap(const float lo[3], const float hi[3]) const {
        for (const Vec3& n : planes_) {
            // The box corner deepest on the inner side of the plane (the "n-vertex").
            const Vec3 v{n.x > 0 ? lo[0] : hi[0], n.y > 0 ? lo[1] : hi[1], n.z > 0 ? lo[2] : hi[2]};
            const Vec3 d = v - eye_;
            if (dot(n, d) > margin * length(d)) return false;
        }
        return true;
    }

    // The same test for four boxes at once, given as their corners' coordinates (lo[a], hi[a]:
    // axis a of the four boxes) in double: bit i set when box i may meet the frustum. A wide
    // BVH node's children are tested this way (wide_entry.cpp).
    int mayOverlap4(const __m256d lo[3], const __m256d hi[3]) const {
        __m256d from[2][3];  // lo and hi relative to the eye
        for (int a = 0; a < 3; ++a) {
            const __m256d e = _mm256_set1_pd(eye_[a]);
            from[0][a] = _mm256_sub_pd(lo[a], e);
            from[1][a] = _mm256_sub_pd(hi[a], e);
        }
        __m256d outside = _mm256_setzero_pd();
        for (const Vec3& n : planes_) {
            const __m256d dx = from[n.x > 0 ? 0 : 1][0], dy = from[n.y > 0 ? 0 : 1][1], dz = from[n.z > 0 ? 0 : 1][2];
            const __m256d depth = _mm256_add_pd(
                _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(n.x), dx), _mm256_mul_pd(_mm256_set1_pd(n.y), dy)),
                _mm256_mul_pd(_mm256_set1_pd(n.z), dz));
            const __m256d length = _mm256_sqrt_pd(
                _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz)));
            outside = _mm256_or_pd(outside, _mm256_cmp_pd(depth, _mm256_mul_pd(_mm256_set1_pd(margin), length), _CMP_GT_OQ));
        }
        return ~_mm256_movemask_pd(outside) & 0xf;
    }

    const Vec3& eye() const { return eye_; }

private:
    static constexpr double margin = 0x1.0p-24;  // see mayOverlap

    Vec3 eye_;
    Vec3 planes_[5];  // unit outward normals of planes through the eye: four sides, then the back
};

}  // namespace raycast
