// An 8-wide BVH whose leaves are groups of four items, for callers that test four items at once
// (a blob's terms, accel/blob_accel.cpp). Two queries: the groups along a ray, nearest box first,
// while the caller lowers the ray's end; and the groups whose box holds a point.
//
// Why not the binary Bvh: a blob's supports overlap heavily (a carbon atom's support reaches
// 3.4 A, its neighbours sit 1.5 A away), so a ray crosses many boxes. On the 10,000-atom
// cluster the binary tree visited 55 nodes (110 box tests) and tested 66 terms one by one for
// a hit ray, keeping 14. Eight-wide nodes test eight boxes in one AVX2 slab test (Wald et al.
// 2008, "Getting Rid of Packets"; Dammertz et al. 2008, "Shallow Bounding Volume
// Hierarchies"): 13 node visits for that ray, and its terms are tested four at a time.
//
// The tree is the binary Bvh's, collapsed: each wide node takes a binary node's two children
// and opens its largest-area inner child until it has eight, so the binary tree's SAH choices
// are kept. A binary leaf (up to Bvh::maxLeafSize items) becomes consecutive groups; `slots()`
// says which binary primitive each group lane holds, so the caller can lay its per-item data
// out in the same order. The node and its slab test are the triangle BVH's (accel/wide_node.h):
// conservative, with boxes rounded outwards by the binary build and exit distances widened as
// Ize 2013 does.
#pragma once

#include <immintrin.h>

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "accel/bvh.h"
#include "accel/wide_node.h"
#include "core/ray.h"

namespace raycast {

class WideBvh {
public:
    static constexpr std::uint32_t groupSize = 4;
    static constexpr std::uint32_t noItem = ~0u;  // an unused lane in slots()

    WideBvh() = default;
    explicit WideBvh(const Bvh& binary);

    bool empty() const { return nodes_.empty(); }
    std::size_t groupCount() const { return slots_.size() / groupSize; }
    // slots()[groupSize * g + lane]: the binary primitive in lane `lane` of group g, or noItem.
    std::span<const std::uint32_t> slots() const { return slots_; }
    std::span<const WideNode> nodes() const { return nodes_; }  // [0] is the root (the GPU copies them)

    // Calls test(group, tMax) for every group in a leaf whose box the ray enters within
    // [tMin, tMax], nearest box first; test may lower tMax, and boxes beyond it are skipped.
    template <class Test>
    void gather(const Ray& ray, double tMin, double& tMax, Test&& test) const;

    // Calls fn(group) for every group in a leaf whose box holds p (or nearly does).
    template <class Fn>
    void forEachAt(const Vec3& p, Fn&& fn) const;

    static constexpr std::uint32_t leafBit = 0x80000000u;
    static constexpr int groupShift = 28;  // a leaf of Bvh::maxLeafSize items spans two groups
    static constexpr std::uint32_t firstMask = (1u << groupShift) - 1;

private:
    // A path pushes at most seven children per wide level; collapsing never deepens the binary
    // tree, whose depth Bvh bounds by 48 SAH levels plus a median-split tail.
    static constexpr int stackSize = 7 * 96 + 1;

    template <class Fn>
    static void forGroups(std::uint32_t leaf, Fn&& fn) {
        const std::uint32_t first = leaf & firstMask;
        const std::uint32_t count = ((leaf & ~leafBit) >> groupShift) + 1;
        for (std::uint32_t g = first; g < first + count; ++g) fn(g);
    }

    // A node's child is an inner node's index, or leafBit | (groups - 1) << groupShift | first group.
    std::vector<WideNode> nodes_;
    std::vector<std::uint32_t> slots_;
};

template <class Test>
void WideBvh::gather(const Ray& ray, double tMin, double& tMax, Test&& test) const {
    if (nodes_.empty()) return;
    float org[3], dir[3];
    for (int a = 0; a < 3; ++a) {
        org[a] = static_cast<float>(ray.origin[a]);
        dir[a] = static_cast<float>(ray.dir[a]);
    }
    const WideRay wideRay(org, dir);
    const __m256 tMin8 = _mm256_set1_ps(static_cast<float>(tMin));

    struct Pending { std::uint32_t ref; float entry; };
    Pending stack[stackSize];
    int top = 0;
    std::uint32_t ref = 0;
    while (true) {
        if (ref & leafBit) {
            forGroups(ref, [&](std::uint32_t g) { test(g, tMax); });
        } else {
            const WideNode& node = nodes_[ref];
            __m256 tNear, hitLanes;
            unsigned mask =
                static_cast<unsigned>(wideRay.hits(node, tMin8, _mm256_set1_ps(cullDistance(tMax)), tNear, hitLanes));
            if (mask) {
                const int first = __builtin_ctz(mask);
                if (!(mask & (mask - 1))) {  // one child: on to it, no stack traffic
                    ref = node.child[first];
                    continue;
                }
                alignas(32) float entry[8];
                _mm256_store_ps(entry, tNear);
                const unsigned rest = mask & (mask - 1);
                if (!(rest & (rest - 1))) {  // two children: one comparison
                    const int second = __builtin_ctz(rest);
                    const bool swap = entry[second] < entry[first];
                    const int nearSlot = swap ? second : first, farSlot = swap ? first : second;
                    stack[top++] = {node.child[farSlot], entry[farSlot]};
                    ref = node.child[nearSlot];
                    continue;
                }
                // More: push them so that the nearest is on top (insertion sort), go on with it.
                const int base = top;
                for (; mask; mask &= mask - 1) {
                    const int slot = __builtin_ctz(mask);
                    const Pending child{node.child[slot], entry[slot]};
                    int j = top++;
                    while (j > base && stack[j - 1].entry < child.entry) {
                        stack[j] = stack[j - 1];
                        --j;
                    }
                    stack[j] = child;
                }
                ref = stack[--top].ref;
                continue;
            }
        }
        // The nearest pending child whose box starts before the (possibly lowered) end.
        const float cull = cullDistance(tMax);
        while (top > 0 && stack[top - 1].entry > cull) --top;
        if (top == 0) return;
        ref = stack[--top].ref;
    }
}

template <class Fn>
void WideBvh::forEachAt(const Vec3& p, Fn&& fn) const {
    if (nodes_.empty()) return;
    // float(p) is within 2^-24 |p| of p, inside the 4e-7 relative margin the boxes were rounded out by.
    const __m256 px = _mm256_set1_ps(static_cast<float>(p.x)), py = _mm256_set1_ps(static_cast<float>(p.y)),
                 pz = _mm256_set1_ps(static_cast<float>(p.z));
    std::uint32_t stack[stackSize];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t ref = stack[--top];
        if (ref & leafBit) {
            forGroups(ref, fn);
            continue;
        }
        const WideNode& node = nodes_[ref];
        const auto within = [&](int row, __m256 v) {
            return _mm256_and_ps(_mm256_cmp_ps(_mm256_load_ps(node.bounds[row]), v, _CMP_LE_OQ),
                                 _mm256_cmp_ps(v, _mm256_load_ps(node.bounds[row + 1]), _CMP_LE_OQ));
        };
        const __m256 inside = _mm256_and_ps(_mm256_and_ps(within(0, px), within(2, py)), within(4, pz));
        for (unsigned mask = static_cast<unsigned>(_mm256_movemask_ps(inside)); mask; mask &= mask - 1)
            stack[top++] = node.child[__builtin_ctz(mask)];
    }
}

}  // namespace raycast
