// Entry-point search for a bundle of rays (accel/frustum.h): walk down from the root while at
// most one child may meet the frustum. Where both may, their parent is the entry: a deeper
// search (Reshetov et al. keep a list of candidate subtrees) would cost more per tile than the
// few box tests it spares each ray in the small scenes where tiles see most of the tree.
#include "accel/bvh.h"

namespace raycast {

std::uint32_t Bvh::entryFor(const Frustum& frustum) const {
    if (nodes_.empty() || !frustum.mayOverlap(nodes_[0].lo, nodes_[0].hi)) return noNode;
    std::uint32_t node = 0;
    while (nodes_[node].count == 0) {
        const std::uint32_t left = nodes_[node].offset;
        const bool l = frustum.mayOverlap(nodes_[left].lo, nodes_[left].hi);
        const bool r = frustum.mayOverlap(nodes_[left + 1].lo, nodes_[left + 1].hi);
        if (l && r) break;
        if (!l && !r) return noNode;
        node = l ? left : left + 1;
    }
    return node;
}

}  // namespace raycast
