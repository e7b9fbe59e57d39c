// Camera rays against the formula of docs/scene-format.md ("Camera"), written out independently here.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/camera.h"
#include "render/sampler.h"

namespace raycast {
namespace {

void expectNear(const Vec3& a, const Vec3& b, double tol = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// x[i,j] = o + d l + ((j + 0.5)/W - 0.5) w right + (0.5 - (i + 0.5)/H) h up, with d = 2 to show d cancels.
Vec3 formulaDirection(const CameraSettings& c, int W, int H, int i, int j) {
    const double d = 2.0;
    const Vec3 l = normalize(c.lookAt - c.position);
    const Vec3 right = normalize(cross(l, c.up));
    const Vec3 up = cross(right, l);
    const double h = 2 * d * std::tan(c.fovY * std::numbers::pi / 360.0);
    const double w = h * W / H;
    const Vec3 x = c.position + d * l + ((j + 0.5) / W - 0.5) * w * right + (0.5 - (i + 0.5) / H) * h * up;
    return normalize(x - c.position);
}

TEST(Camera, CornersAndCentreFollowTheFormula) {
    CameraSettings c;
    c.position = {1, 2, 3};
    c.lookAt = {4, 0, -5};
    c.up = {0.1, 1, 0.2};
    c.fovY = 50;
    const int W = 320, H = 200;
    const Camera camera(c, W, H);
    for (auto [i, j] : {std::pair{0, 0}, {0, W - 1}, {H - 1, 0}, {H - 1, W - 1}, {H / 2, W / 2}}) {
        const Ray ray = camera.pixelCentreRay(i, j);
        expectNear(ray.origin, c.position);
        expectNear(ray.dir, formulaDirection(c, W, H, i, j));
    }
}

TEST(Camera, RowZeroIsAtTheTopAndColumnZeroAtTheLeft) {
    CameraSettings c;  // at the origin looking down -z, y up: right is +x
    const Camera camera(c, 100, 100);
    const Ray topLeft = camera.pixelCentreRay(0, 0);
    EXPECT_GT(topLeft.dir.y, 0);
    EXPECT_LT(topLeft.dir.x, 0);
    EXPECT_LT(topLeft.dir.z, 0);
}

TEST(Camera, VerticalFieldOfViewSpansTheImageHeight) {
    CameraSettings c;
    c.fovY = 90;
    const Camera camera(c, 40, 20);
    // The top edge of the image (py = 0) at the centre column is 45 degrees above the view axis.
    const Ray top = camera.rayThrough(20, 0);
    EXPECT_NEAR(std::atan2(top.dir.y, -top.dir.z), std::numbers::pi / 4, 1e-12);
    // The width follows the aspect ratio: the right edge is at atan(2 tan 45deg).
    const Ray right = camera.rayThrough(40, 10);
    EXPECT_NEAR(right.dir.x / -right.dir.z, 2.0, 1e-12);
}

TEST(Sampler, OneSampleIsThePixelCentre) {
    const PixelOffset p = samplePosition(12345, 0, 1);
    EXPECT_EQ(p.x, 0.5);
    EXPECT_EQ(p.y, 0.5);
}

TEST(Sampler, SquareCountsPutOneSampleInEachCell) {
    for (std::uint64_t pixel : {0ull, 7ull, 99999ull}) {
        std::vector<int> cells(16, 0);
        for (int s = 0; s < 16; ++s) {
            const PixelOffset p = samplePosition(pixel, s, 16);
            ASSERT_GE(p.x, 0); ASSERT_LT(p.x, 1); ASSERT_GE(p.y, 0); ASSERT_LT(p.y, 1);
            ++cells[static_cast<int>(p.y * 4) * 4 + static_cast<int>(p.x * 4)];
        }
        for (int c : cells) EXPECT_EQ(c, 1);
    }
}

TEST(Sampler, OtherCountsAreStratifiedAlongBothAxes) {
    for (int n : {2, 3, 5, 6, 8, 12}) {
        std::vector<int> xs(n, 0), ys(n, 0);
        for (int s = 0; s < n; ++s) {
            const PixelOffset p = samplePosition(42, s, n);
            ++xs[static_cast<int>(p.x * n)];
            ++ys[static_cast<int>(p.y * n)];
        }
        for (int k = 0; k < n; ++k) {
            EXPECT_EQ(xs[k], 1) << n;
            EXPECT_EQ(ys[k], 1) << n;
        }
    }
}

TEST(Sampler, SamePositionsEveryCall) {
    for (int s = 0; s < 8; ++s) {
        const PixelOffset a = samplePosition(777, s, 8), b = samplePosition(777, s, 8);
        EXPECT_EQ(a.x, b.x);
        EXPECT_EQ(a.y, b.y);
    }
    EXPECT_NE(samplePosition(1, 0, 4).x, samplePosition(2, 0, 4).x);  // pixels differ from each other
}

}  // namespace
}  // namespace raycast
