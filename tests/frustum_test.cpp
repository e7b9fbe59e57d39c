// Tile frustums (accel/frustum.h; the entries they give: scene_bvh_test.cpp, mesh_test.cpp): culling must never drop a box or a primitive
// that a ray of the tile would hit, or pictures would change.
#include <gtest/gtest.h>

#include <random>

#include "accel/frustum.h"
#include "core/aabb.h"
#include "looking_down_z.h"

namespace raycast {
namespace {

bool overlaps(const Frustum& f, const Aabb& b) {
    const float lo[3] = {float(b.lo.x), float(b.lo.y), float(b.lo.z)};
    const float hi[3] = {float(b.hi.x), float(b.hi.y), float(b.hi.z)};
    return f.mayOverlap(lo, hi);
}

TEST(Frustum, CullsBoxesWhollyOutsideASideOrBehindTheEye) {
    const Camera camera(lookingDownZ(), 100, 100);
    const Frustum whole = camera.frustumThrough(0, 0, 100, 100);  // 60 degrees: |x|, |y| < 0.577 z
    EXPECT_TRUE(overlaps(whole, {{-1, -1, 9}, {1, 1, 11}}));         // straight ahead
    EXPECT_TRUE(overlaps(whole, {{-100, -100, 5}, {100, 100, 6}}));  // wider than the view
    EXPECT_FALSE(overlaps(whole, {{7, -1, 9}, {8, 1, 11}}));         // beyond the right side
    EXPECT_FALSE(overlaps(whole, {{-1, 7, 9}, {1, 8, 11}}));         // above
    EXPECT_FALSE(overlaps(whole, {{-1, -1, -11}, {1, 1, -9}}));      // behind the eye
    EXPECT_TRUE(overlaps(whole, {{-1, -1, -1}, {1, 1, 1}}));         // around the eye

    // The top-left quarter of the image. The notes' right = l x u is -x for this camera, so the
    // quarter looks towards +x, +y.
    const Frustum quarter = camera.frustumThrough(0, 0, 50, 50);
    EXPECT_TRUE(overlaps(quarter, {{2, 1, 9}, {3, 2, 11}}));
    EXPECT_FALSE(overlaps(quarter, {{-3, 1, 9}, {-2, 2, 11}}));
    EXPECT_FALSE(overlaps(quarter, {{2, -2, 9}, {3, -1, 11}}));
}

TEST(Frustum, NeverCullsABoxThatARayThroughTheRectangleEnters) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0, 1), pos(-30, 30), size(0.01, 5);
    CameraSettings settings = lookingDownZ();
    settings.position = {3, -2, -40};
    const Camera camera(settings, 640, 480);
    int entered = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const double x0 = 600 * unit(rng), y0 = 440 * unit(rng);
        const double x1 = x0 + 40 * unit(rng) + 1e-3, y1 = y0 + 40 * unit(rng) + 1e-3;
        const Vec3 lo{pos(rng), pos(rng), pos(rng)};
        const Aabb box{lo, lo + Vec3{size(rng), size(rng), size(rng)}};
        const Frustum frustum = camera.frustumThrough(x0, y0, x1, y1);
        // Rays through the rectangle's corners and edges, where culling errors would show first.
        for (int k = 0; k < 16; ++k) {
            const double u = k < 8 ? (k & 1) : unit(rng), v = k < 8 ? ((k >> 1) & 1) : unit(rng);
            const Ray ray = camera.rayThrough(x0 + u * (x1 - x0), y0 + v * (y1 - y0));
            double tNear = 0, tFar = INFINITY;
            if (!clipToBox(box, ray, tNear, tFar)) continue;
            ++entered;
            ASSERT_TRUE(overlaps(frustum, box)) << "trial " << trial;
            break;
        }
    }
    EXPECT_GT(entered, 100);  // the trials did reach boxes
}

TEST(Frustum, TheFourBoxTestAgreesWithTheOneBoxTest) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(0, 1), pos(-30, 30), size(0.01, 20);
    CameraSettings settings = lookingDownZ();
    settings.position = {3, -2, -40};
    const Camera camera(settings, 640, 480);
    int kept = 0, culled = 0;
    for (int trial = 0; trial < 5000; ++trial) {
        const double x0 = 600 * unit(rng), y0 = 440 * unit(rng);
        const Frustum frustum = camera.frustumThrough(x0, y0, x0 + 40 * unit(rng) + 1e-3, y0 + 40 * unit(rng) + 1e-3);
        alignas(32) double lo[3][4], hi[3][4];
        int expected = 0;
        for (int box = 0; box < 4; ++box) {
            float l[3], h[3];
            for (int a = 0; a < 3; ++a) {
                l[a] = static_cast<float>(pos(rng));
                h[a] = static_cast<float>(l[a] + size(rng));
                lo[a][box] = l[a];
                hi[a][box] = h[a];
            }
            expected |= frustum.mayOverlap(l, h) << box;
        }
        const __m256d loV[3] = {_mm256_load_pd(lo[0]), _mm256_load_pd(lo[1]), _mm256_load_pd(lo[2])};
        const __m256d hiV[3] = {_mm256_load_pd(hi[0]), _mm256_load_pd(hi[1]), _mm256_load_pd(hi[2])};
        ASSERT_EQ(frustum.mayOverlap4(loV, hiV), expected) << "trial " << trial;
        kept += __builtin_popcount(static_cast<unsigned>(expected));
        culled += 4 - __builtin_popcount(static_cast<unsigned>(expected));
    }
    EXPECT_GT(kept, 100);  // both answers occurred
    EXPECT_GT(culled, 100);
}

}  // namespace
}  // namespace raycast
