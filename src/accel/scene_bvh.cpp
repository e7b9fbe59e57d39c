#include "accel/scene_bvh.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include "core/float_round.h"

namespace raycast {

SceneBvh::SceneBvh(std::span<const Aabb> boxes, std::span<const std::uint32_t> ids, std::span<const Ball> balls) {
    if (boxes.size() > maxPrimitives) throw std::length_error("too many objects for the scene BVH");
    // Every leaf holds at least one primitive, so there are at most as many packs; the pages of
    // those never written are never touched, and trimmed after the build.
    packs_ = PageArray<LeafPack>(boxes.size());
    ids_ = PageArray<Ids>(boxes.size());
    std::atomic<std::uint32_t> nextPack{0};
    const auto refs = [&](std::size_t begin, std::size_t end, WidePrimRef* out) {
        for (std::size_t i = begin; i < end; ++i) {
            const Aabb& b = boxes[i];
            const __m128 lo = _mm_setr_ps(outwardLower(b.lo.x), outwardLower(b.lo.y), outwardLower(b.lo.z), 0);
            const __m128 hi = _mm_setr_ps(outwardUpper(b.hi.x), outwardUpper(b.hi.y), outwardUpper(b.hi.z), 0);
            *out++ = WidePrimRef::of(lo, hi, static_cast<std::uint32_t>(i));
        }
    };
    const WideLeafMaker leaves{leafSize, [&](const WidePrimRef* refs, std::size_t count) {
        const std::uint32_t pack = nextPack.fetch_add(1);
        LeafPack& p = packs_[pack];
        Ids& leafIds = ids_[pack];
        for (std::size_t k = 0; k < leafPackWidth; ++k) {
            if (k >= count) {
                p.set(static_cast<int>(k), Ball{{}, INFINITY});
                leafIds[k] = 0;
                continue;
            }
            const std::uint32_t i = refs[k].id();
            p.set(static_cast<int>(k), balls.empty() ? ballAround(boxes[i]) : balls[i]);
            leafIds[k] = ids.empty() ? i : ids[i];
        }
        return wideLeafBit | static_cast<std::uint32_t>(count - 1) << countShift | pack;
    }};
    root_ = buildWideBvh(boxes.size(), refs, leaves, nodes_);
    if (root_ & wideLeafBit && root_ != wideEmptyChild) {
        // A tree of one leaf gets a root node all the same, whose one slot holds the leaf's box:
        // tiles whose frustum misses it then cast no ray (entryFor), as in any larger tree.
        nodes_ = PageArray<WideNode>(1);
        WideNode& top = nodes_[0];
        for (int row = 0; row < 6; ++row) std::fill_n(top.bounds[row], wideBvhWidth, row % 2 ? -INFINITY : INFINITY);
        std::fill_n(top.child, wideBvhWidth, wideEmptyChild);
        for (const Aabb& b : boxes)
            for (int a = 0; a < 3; ++a) {
                top.bounds[2 * a][0] = std::min(top.bounds[2 * a][0], outwardLower(b.lo[a]));
                top.bounds[2 * a + 1][0] = std::max(top.bounds[2 * a + 1][0], outwardUpper(b.hi[a]));
            }
        top.child[0] = root_;
        root_ = 0;
    }
    nodeCount_ = nodes_.size();
    packCount_ = nextPack.load();
    packs_.trim(packCount_);
    ids_.trim(packCount_);
}

TileEntry SceneBvh::entryFor(const Frustum& frustum) const {
    TileEntry entry = wide_traverse::entryFor(nodes_.data(), root_, frustum);
    if (entry.ref == root_) entry.ref = 0;
    return entry;
}

}  // namespace raycast
