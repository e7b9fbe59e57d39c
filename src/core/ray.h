// A ray x(t) = o + t v (the notes' Step 1); `dir` is unit length for camera, shadow and
// reflection rays, so t is a distance.
#pragma once

#include "core/vec.h"

namespace raycast {

struct Ray {
    Vec3 origin;  // o
    Vec3 dir;     // v

    constexpr Vec3 at(double t) const { return origin + t * dir; }
};

}  // namespace raycast
