// A ball |x - centre| <= radius: the bounding sphere of an object, which the scene BVH's leaves
// test against a ray before the object's own test (accel/leaf_pack.h).
#pragma once

#include "core/vec.h"

namespace raycast {

struct Ball {
    Vec3 centre;
    double radius = 0;
};

}  // namespace raycast
