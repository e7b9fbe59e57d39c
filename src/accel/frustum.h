// The pyramid of rays from one eye through a rectangle of the image plane: a tile's primary
// rays. The BVH is traversed once with it per tile (Reshetov, Soupikov and Hurley 2005,
// "Multi-level ray tracing algorithm", entry-point search) so that each of the tile's rays can
// start below the root, or not be traced at all when nothing lies in the pyramid.
#pragma once

#include <immintrin.h>

#include <cmath>

#include "accel/wide_build.h"
#include "accel/wide_node.h"
#include "core/vec.h"

namespace raycast {

class Frustum {
public:
    // `corners` are four points of the image plane in order around the rectangle, `forward` the
    // viewing direction (every ray of the bundle has a positive component along it).
    Frustum(const Vec3& eye, const Vec3 (&corners)[4], const Vec3& forward)
        : eye_(eye), eyeMagnitude_(maxComponent(abs(eye))) {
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

    // Which of an 8-wide BVH node's children may meet the frustum, as a mask of its slots (empty
    // slots clear). The frustum is exact (double) but a traversal tests float rays: the origin
    // and direction rounded to float, off the frustum's rays by up to 2^-24 of the eye's and the
    // box's largest coordinate. Boxes are grown by 2^-20 of that before the test, sixteen times
    // the rounding, and tested four at a time in double (the scalar test of eight children was
    // most of the entry search's time, docs/meshes.md).
    int mayOverlap8(const WideNode& node) const {
        constexpr double floatSlack = 0x1.0p-20;
        const __m256d absMask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
        int mask = 0;
        for (int half = 0; half < 2; ++half) {
            __m256d bound[6];
            __m256d magnitude = _mm256_set1_pd(eyeMagnitude_);
            for (int row = 0; row < 6; ++row) {
                bound[row] = _mm256_cvtps_pd(_mm_load_ps(&node.bounds[row][4 * half]));
                magnitude = _mm256_max_pd(magnitude, _mm256_and_pd(bound[row], absMask));
            }
            const __m256d slack = _mm256_mul_pd(magnitude, _mm256_set1_pd(floatSlack));
            __m256d lo[3], hi[3];
            for (int a = 0; a < 3; ++a) {
                lo[a] = _mm256_sub_pd(bound[2 * a], slack);
                hi[a] = _mm256_add_pd(bound[2 * a + 1], slack);
            }
            mask |= mayOverlap4(lo, hi) << (4 * half);
        }
        for (int slot = 0; slot < wideBvhWidth; ++slot)
            if (node.child[slot] == wideEmptyChild) mask &= ~(1 << slot);
        return mask;
    }

    const Vec3& eye() const { return eye_; }

private:
    static constexpr double margin = 0x1.0p-24;  // see mayOverlap

    Vec3 eye_;
    double eyeMagnitude_;  // its largest coordinate's magnitude
    Vec3 planes_[5];  // unit outward normals of planes through the eye: four sides, then the back
};

}  // namespace raycast
