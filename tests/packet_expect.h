// The packet queries' contract (SceneAccel::intersect8 and occluded8): each active lane of a
// bundle of eight rays gets exactly its single ray's answers, so that pictures do not change by
// a bit. One bundle is checked here; the tests make the bundles and add their own checks.
#pragma once

#include <gtest/gtest.h>

#include <cmath>

#include "accel/scene_accel.h"

namespace raycast {

struct PacketTally {
    int hits = 0;     // active lanes that hit something
    int blocked = 0;  // active lanes whose shadow query is occluded
};

// `afterPacket(hits, found)` runs right after the packet's nearest-hit query, before any other
// query reuses the scratch (as Shader::shadePacket takes its surfaces); `eachHit(lane, packet,
// single)` adds checks for a lane that hit. The shadow query runs each lane to its own tMax.
template <class AfterPacket, class EachHit>
void expectBundleAnswersAsSingleRays(const SceneAccel& accel, const Ray (&rays)[8], unsigned active,
                                     const double (&tMax)[8], TraversalScratch& scratch, PacketTally& tally,
                                     AfterPacket afterPacket, EachHit eachHit) {
    Hit packet[8];
    const unsigned found = accel.intersect8(rays, active, 0.0, INFINITY, packet, rootEntry, scratch);
    afterPacket(packet, found);
    const unsigned shadowed = accel.occluded8(rays, active, 0.0, tMax, scratch);
    for (int i = 0; i < 8; ++i) {
        if (!(active >> i & 1)) {
            ASSERT_FALSE(found >> i & 1) << "inactive lane " << i;
            ASSERT_FALSE(shadowed >> i & 1) << "inactive lane " << i;
            continue;
        }
        Hit single;
        const bool any = accel.intersect(rays[i], 0.0, INFINITY, single, rootEntry, scratch);
        ASSERT_EQ(bool(found >> i & 1), any) << "lane " << i;
        if (any) {
            ++tally.hits;
            EXPECT_EQ(packet[i].object, single.object) << "lane " << i;
            EXPECT_EQ(packet[i].surface.t, single.surface.t) << "lane " << i << ", object " << single.object;
            EXPECT_EQ(packet[i].surface.part, single.surface.part) << "lane " << i;
            eachHit(i, packet[i], single);
        }
        const bool occluded = accel.occluded(rays[i], 0.0, tMax[i], scratch);
        ASSERT_EQ(bool(shadowed >> i & 1), occluded) << "lane " << i;
        tally.blocked += occluded;
    }
}

}  // namespace raycast
