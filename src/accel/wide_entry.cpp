// Entry-point search in an 8-wide BVH (the mesh's triangle BVH, the scene's BVH) for a bundle of
// rays (accel/frustum.h; Reshetov, Soupikov and Hurley 2005): the tile's entry is a frontier of at most eight subtrees that
// together hold every box the frustum may meet. A tile's primary rays then begin with one node
// test of the frontier's boxes instead of the levels above them, or are not traced at all.
//
// The frontier starts as the root alone; an inner node of it is replaced by those of its
// children whose boxes may meet the frustum, for as long as the frontier keeps to eight
// entries. A node meeting none or one child is always replaced (the frontier shrinks or keeps
// its size); of the others, the one with the largest box goes first, since the most of the
// tile's rays would test it. Leaves stay. On the bench's meshes this nearly halves the wide
// nodes a primary ray tests against a single entry node (docs/meshes.md, "BVH").
#include <immintrin.h>

#include <cmath>

#include "accel/wide_traverse.h"

namespace raycast {
namespace {

// One subtree of the frontier: its reference, its box as its parent stores it (exact floats,
// which the synthetic node's slot copies), and, for an inner node once tested, which of its
// children may meet the frustum.
struct Member {
    std::uint32_t ref;
    const WideNode* parent;  // null for the root
    int slot;                // in the parent
    int meets = -1;          // mask of the node's children that may meet; -1 until tested
    double area;             // half the surface of the box: the root's counts as infinite
};

double halfArea(const WideNode& node, int slot) {
    const double x = node.bounds[1][slot] - node.bounds[0][slot], y = node.bounds[3][slot] - node.bounds[2][slot],
                 z = node.bounds[5][slot] - node.bounds[4][slot];
    return x * y + y * z + z * x;
}

}  // namespace

TileEntry wide_traverse::entryFor(const WideNode* nodes, std::uint32_t root, const Frustum& frustum) {
    TileEntry entry;
    entry.ref = root;
    if (root == wideEmptyChild || (root & wideLeafBit)) return entry;
    Member frontier[wideBvhWidth];
    int size = 1;
    frontier[0] = {root, nullptr, 0, -1, INFINITY};
    while (true) {
        int chosen = -1;
        for (int i = 0; i < size; ++i) {
            Member& m = frontier[i];
            if (m.ref & wideLeafBit) continue;
            if (m.meets < 0) m.meets = frustum.mayOverlap8(nodes[m.ref]);
            const int count = __builtin_popcount(static_cast<unsigned>(m.meets));
            if (count <= 1) {  // shrinks the frontier or keeps its size: always
                chosen = i;
                break;
            }
            if (size - 1 + count <= wideBvhWidth && (chosen < 0 || m.area > frontier[chosen].area)) chosen = i;
        }
        if (chosen < 0) break;
        const Member opened = frontier[chosen];
        frontier[chosen] = frontier[--size];
        const WideNode& node = nodes[opened.ref];
        for (unsigned mask = static_cast<unsigned>(opened.meets); mask; mask &= mask - 1) {
            const int slot = __builtin_ctz(mask);
            frontier[size++] = {node.child[slot], &node, slot, -1, halfArea(node, slot)};
        }
    }
    if (size == 0) {
        entry.ref = wideEmptyChild;
    } else if (size == 1) {
        entry.ref = frontier[0].ref;
    } else {
        entry.ref = TileEntry::synthetic;
        for (int slot = 0; slot < wideBvhWidth; ++slot) {
            entry.node.child[slot] = slot < size ? frontier[slot].ref : wideEmptyChild;
            for (int row = 0; row < 6; ++row)
                entry.node.bounds[row][slot] = slot < size ? frontier[slot].parent->bounds[row][frontier[slot].slot]
                                                           : (row % 2 ? -INFINITY : INFINITY);
        }
    }
    return entry;
}

}  // namespace raycast
