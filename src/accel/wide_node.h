// The node of the 8-wide triangle BVH (accel/triangle_bvh.h): eight children's boxes, tested by
// one AVX2 slab test, and their references.
#pragma once

#include <cstdint>

namespace raycast {

// Eight children's boxes as rows lo x, hi x, lo y, hi y, lo z, hi z; empty slots have lo = +inf
// and hi = -inf, which every ray misses. 256 bytes: four cache lines.
struct alignas(64) WideNode {
    float bounds[6][8];
    std::uint32_t child[8];  // inner node index, TriangleBvh::leafBit | pack index, or TriangleBvh::emptyChild
};
static_assert(sizeof(WideNode) == 256);

}  // namespace raycast
