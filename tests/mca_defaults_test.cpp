// Which Open MPI parameter files choose the message layer themselves, so that raycast's own
// default (ob1, for a job on one machine) stays out of their way.
#include <gtest/gtest.h>

#include "cluster/mca_defaults.h"

namespace raycast {
namespace {

TEST(McaDefaults, ExclusionsOfOtherLayersLeaveTheChoiceOpen) {
    // Debian 12's /etc/openmpi/openmpi-mca-params.conf.
    EXPECT_FALSE(choosesMessageLayer("# comment\nbtl_base_warn_component_unused=0\nmtl = ^ofi\n"
                                     "btl = ^uct,openib,ofi\npml = ^ucx\nosc = ^ucx,pt2pt\n"));
    EXPECT_FALSE(choosesMessageLayer(""));
    EXPECT_FALSE(choosesMessageLayer("pml_ucx_verbose = 1\n# pml = ucx\nxpml = ucx\n"));
}

TEST(McaDefaults, NamingALayerOrExcludingOb1ChoosesIt) {
    EXPECT_TRUE(choosesMessageLayer("pml = ucx\n"));
    EXPECT_TRUE(choosesMessageLayer("  mtl=psm2   # Omni-Path\r\n"));
    EXPECT_TRUE(choosesMessageLayer("btl = self,vader\npml = ^ob1,v"));
    EXPECT_TRUE(choosesMessageLayer("pml = ob1"));
}

}  // namespace
}  // namespace raycast
