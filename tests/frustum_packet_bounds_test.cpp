// The frustum packet's set-up (accel/wide_frustum_traverse.h): the interval bounds of a group's
// far reciprocals are the near reciprocals' bounds times wideRobustScale, which must equal the
// least and largest of the lanes' own far reciprocals bit for bit (rounding is monotone), and
// the directions the packet keeps for the leaves' watertight set-up (watertightRays from
// vectors) are the rays' own, so that set-up is the constructor's lane by lane.
#include <gtest/gtest.h>

#include <immintrin.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "accel/wide_frustum_traverse.h"
#include "geometry/watertight_triangle.h"

namespace raycast {
namespace {

std::uint32_t bits(float x) { return std::bit_cast<std::uint32_t>(x); }

float lane(__m256 v, int i) {
    alignas(32) float out[8];
    _mm256_store_ps(out, v);
    return out[i];
}

TEST(FrustumPacketBounds, FarReciprocalBoundsAreTheLanesLeastAndLargestBitForBit) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> unit(-1, 1), exponent(-30, 30);
    int groups = 0, watertight = 0;
    for (int bundle = 0; bundle < 20000; ++bundle) {
        float origin[8][3], dir[8][3];
        for (int i = 0; i < 8; ++i)
            for (int k = 0; k < 3; ++k) {
                origin[i][k] = unit(rng) * 10;
                // Magnitudes over many binades, so the products round in every position.
                dir[i][k] = unit(rng) * std::exp2(exponent(rng) / 3);
                if (bundle % 4 == 0) dir[i][k] = std::copysign(dir[i][k], dir[0][k]);  // one octant
            }
        const unsigned active = bundle % 3 == 0 ? (static_cast<unsigned>(rng()) & 0xffu) | 1u : 0xffu;
        wide_frustum::Packet packet(origin, dir, active);
        for (unsigned left = packet.finite; left;) {
            const unsigned group = packet.octantOf(left);
            left &= ~group;
            packet.bound(group);
            ++groups;
            for (int k = 0; k < 3; ++k) {
                float lo = INFINITY, hi = -INFINITY;
                for (unsigned a = group; a; a &= a - 1) {
                    const float far = lane(packet.invDirFar[k], __builtin_ctz(a));
                    lo = std::min(lo, far);
                    hi = std::max(hi, far);
                }
                for (int i = 0; i < 8; ++i) {
                    ASSERT_EQ(bits(lane(packet.invFarLo[k], i)), bits(lo)) << bundle << ' ' << k;
                    ASSERT_EQ(bits(lane(packet.invFarHi[k], i)), bits(hi)) << bundle << ' ' << k;
                }
            }
            // The leaves' set-up from the packet's direction vectors, lane by lane the constructor's.
            WatertightRay rays[8];
            watertightRays(origin, packet.direction[0], packet.direction[1], packet.direction[2], group, rays);
            for (unsigned a = group; a; a &= a - 1) {
                const int i = __builtin_ctz(a);
                const WatertightRay single(origin[i], dir[i]);
                ASSERT_EQ(rays[i].kx, single.kx);
                ASSERT_EQ(rays[i].ky, single.ky);
                ASSERT_EQ(rays[i].kz, single.kz);
                ASSERT_EQ(bits(rays[i].sx), bits(single.sx)) << bundle << ' ' << i;
                ASSERT_EQ(bits(rays[i].sy), bits(single.sy)) << bundle << ' ' << i;
                ASSERT_EQ(bits(rays[i].sz), bits(single.sz)) << bundle << ' ' << i;
                ++watertight;
            }
        }
    }
    EXPECT_GT(groups, 20000);
    EXPECT_GT(watertight, 60000);
}

}  // namespace
}  // namespace raycast
