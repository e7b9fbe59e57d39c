// The boxes of the few objects a scene asks without its BVH (SceneAccel, "A scene of a few
// bounded objects"), in lanes of double; their slab test is accel/listed_slabs.h.
#pragma once

#include <algorithm>
#include <cstdint>

#include "core/aabb.h"

namespace raycast {

struct ListedBoxes {
    static constexpr unsigned most = 16;
    alignas(32) double lo[3][most] = {};
    alignas(32) double hi[3][most] = {};
    // Lane g: the box around the boxes of lanes 4g to 4g + 3 (those below count), tested first
    // when there are more than four: a group whose box the ray misses has none of its lanes met.
    alignas(32) double groupLo[3][most / 4] = {};
    alignas(32) double groupHi[3][most / 4] = {};
    std::uint32_t object[most] = {};
    unsigned count = 0;         // lanes [0, count) hold boxes
    bool nearestFirst = false;  // how SceneAccel asks the objects

    void push(const Aabb& box, std::uint32_t id) {
        const unsigned g = count / 4;
        for (int a = 0; a < 3; ++a) {
            lo[a][count] = box.lo[a];
            hi[a][count] = box.hi[a];
            groupLo[a][g] = count % 4 == 0 ? box.lo[a] : std::min(groupLo[a][g], box.lo[a]);
            groupHi[a][g] = count % 4 == 0 ? box.hi[a] : std::max(groupHi[a][g], box.hi[a]);
        }
        object[count++] = id;
    }
};

}  // namespace raycast
