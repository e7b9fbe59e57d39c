// The grants of the MPI dealer (guided self-scheduling counted with the asking rank's holding).
#include <gtest/gtest.h>

#include "cluster/guided_grants.h"

namespace raycast {
namespace {

TEST(GuidedGrants, ARankHoldingNothingGetsAShareOfWhatIsLeft) {
    EXPECT_EQ(grantSize(8160, 0, 2, 8), 2040u);  // a quarter at 2 ranks
    EXPECT_EQ(grantSize(8160, 0, 4, 8), 1020u);  // an eighth at 4
    EXPECT_EQ(grantSize(9, 0, 2, 1), 3u);        // rounded up
}

TEST(GuidedGrants, WhatARankHoldsCountsAgainstItsShare) {
    EXPECT_EQ(grantSize(8000, 1000, 2, 8), 1250u);  // (8000 + 1000) / 4 - 1000
    EXPECT_EQ(grantSize(74, 144, 2, 4), 4u);        // holds more than its share: only what it asked for
}

TEST(GuidedGrants, NeverMoreThanIsLeftAndFewerThanAskedOnlyAtTheEnd) {
    EXPECT_EQ(grantSize(3, 0, 2, 8), 3u);
    EXPECT_EQ(grantSize(0, 5, 2, 8), 0u);
    for (std::size_t left = 0; left < 200; ++left)
        for (std::size_t held = 0; held < 50; held += 7) {
            const std::size_t grant = grantSize(left, held, 3, 8);
            EXPECT_LE(grant, left);
            EXPECT_TRUE(grant >= 8 || grant == left) << left << " " << held;
        }
}

TEST(GuidedGrants, FirstSharesLeaveRankZeroTheLargestPart) {
    EXPECT_EQ(firstShare(8160, 2), 2040u);
    EXPECT_EQ(firstShare(3, 2), 0u);  // too few items: every rank asks
    EXPECT_GE(8160 - 3 * firstShare(8160, 4), firstShare(8160, 4));
}

}  // namespace
}  // namespace raycast
