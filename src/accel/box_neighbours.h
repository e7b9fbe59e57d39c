// Which boxes overlap a given box, for the scene's shortcut for rays that start inside an object
// (SceneAccel::intersectInside): a ray leaving from within box B meets, before it reaches a hit
// inside B, only objects whose boxes overlap B (the segment up to that hit lies in B, since
// boxes are convex), so those few objects decide its nearest hit without the BVH.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/aabb.h"

namespace raycast {

// The box of box i widened by a margin proportional to its coordinates' magnitude (2^-16 of
// the largest), far beyond the rounding of any hit point an object test reports in its box.
Aabb widenedBox(const Aabb& box);

inline bool overlaps(const Aabb& a, const Aabb& b) {
    return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
           b.lo.z <= a.hi.z;
}

inline bool contains(const Aabb& box, const Vec3& p) {
    return p.x >= box.lo.x && p.x <= box.hi.x && p.y >= box.lo.y && p.y <= box.hi.y && p.z >= box.lo.z &&
           p.z <= box.hi.z;
}

struct BoxNeighbours {
    static constexpr std::uint32_t most = 3;
    static constexpr std::uint32_t unknown = ~0u;  // more than `most`, or too costly to find out
    std::uint32_t count = unknown;
    std::array<std::uint32_t, most> index{};  // into the boxes given to boxNeighbours
};

// For each i in `queried`, the other boxes among `boxes` (already widened) that overlap boxes[i]:
// a sweep along x over the boxes sorted by their lower x (boxes much wider than most checked by
// every query), each query scanning at most a fixed
// number of boxes (beyond it, or beyond BoxNeighbours::most overlaps, the answer is `unknown`).
std::vector<BoxNeighbours> boxNeighbours(std::span<const Aabb> boxes, std::span<const std::uint32_t> queried);

}  // namespace raycast
