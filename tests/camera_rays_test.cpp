// The packets' camera rays (Camera::raysThrough) against the single rays (Camera::rayThrough):
// each lane's ray must be the scalar one's bit for bit, so that a packet's pixels are the
// single-ray path's.
#include <gtest/gtest.h>

#include <bit>
#include <random>

#include "render/camera.h"

namespace raycast {
namespace {

bool sameBits(const Vec3& a, const Vec3& b) {
    return std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
           std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y) &&
           std::bit_cast<std::uint64_t>(a.z) == std::bit_cast<std::uint64_t>(b.z);
}

TEST(CameraRays, FourAtATimeAreTheSingleRaysToTheBit) {
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> coordinate(-50, 50), fov(5, 120), unit(0, 1);
    std::uniform_int_distribution<int> size(1, 4000), count(1, 8);
    int rays = 0;
    for (int camera = 0; camera < 200; ++camera) {
        CameraSettings settings;
        settings.position = {coordinate(rng), coordinate(rng), coordinate(rng)};
        settings.lookAt = settings.position + Vec3{coordinate(rng), coordinate(rng), coordinate(rng)};
        settings.fovY = fov(rng);
        if (camera == 0) settings = {{0, 2, -10}, {0, 1.6, 0}, {0, 1, 0}, 40};  // scenes/notes-style.scene
        const int width = camera == 0 ? 1920 : size(rng), height = camera == 0 ? 1080 : size(rng);
        const Camera cam(settings, width, height);
        for (int packet = 0; packet < 200; ++packet) {
            const int n = count(rng);
            double px[8], py[8];
            for (int i = 0; i < n; ++i) {
                // pixel centres, the picture's corners and points within pixels
                px[i] = packet % 3 == 0 ? (rng() % width) + 0.5 : packet % 3 == 1 ? (i % 2) * width : unit(rng) * width;
                py[i] = packet % 3 == 0 ? (rng() % height) + 0.5 : packet % 3 == 1 ? (i / 2 % 2) * height : unit(rng) * height;
            }
            Ray packed[8];
            const Ray untouched{{-1, -2, -3}, {-4, -5, -6}};
            std::fill_n(packed, 8, untouched);
            cam.raysThrough(px, py, n, packed);
            for (int i = 0; i < 8; ++i) {
                if (i >= n) {
                    EXPECT_TRUE(sameBits(packed[i].origin, untouched.origin) && sameBits(packed[i].dir, untouched.dir));
                    continue;
                }
                const Ray single = cam.rayThrough(px[i], py[i]);
                ASSERT_TRUE(sameBits(single.origin, packed[i].origin)) << "camera " << camera << " lane " << i;
                ASSERT_TRUE(sameBits(single.dir, packed[i].dir))
                    << "camera " << camera << " lane " << i << ": " << single.dir.x << ' ' << single.dir.y << ' '
                    << single.dir.z << " against " << packed[i].dir.x << ' ' << packed[i].dir.y << ' ' << packed[i].dir.z;
                ++rays;
            }
        }
    }
    EXPECT_GT(rays, 100000);
}

}  // namespace
}  // namespace raycast
