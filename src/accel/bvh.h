// Bounding volume hierarchy over axis-aligned boxes: built with binned SAH (Wald 2007, "On fast
// Construction of SAH-based Bounding Volume Hierarchies"), traversed nearest-child-first.
//
// The BVH knows only boxes and primitive indices; callers supply the primitive test as a
// callable. It is the tree a blob's 8-wide term BVH is collapsed from (accel/wide_bvh.h), and
// the binary tree over a scene's objects that SceneAccel::bvh() gives consumers which traverse
// binary trees (the CPU queries use the 8-wide accel/scene_bvh.h).
// Nodes are 32 bytes (two per cache line) with float bounds rounded outwards, so a float slab test
// never culls a box that the double-precision primitive test would hit.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/aabb.h"
#include "core/ray.h"

namespace raycast {

struct BvhNode {
    float lo[3];
    std::uint32_t offset;  // leaf: first entry in Bvh::primitives; interior: index of the left child (right = left + 1)
    float hi[3];
    std::uint32_t count;   // primitives in a leaf; 0 marks an interior node
};
static_assert(sizeof(BvhNode) == 32);

// A ray prepared for many slab tests (Williams et al. 2005, "An Efficient and Robust Ray-Box
// Intersection Algorithm"): float origin and reciprocal direction.
struct BoxRay {
    float origin[3];
    float invDir[3];

    explicit BoxRay(const Ray& ray);

    // Entry distance into the node's box when the ray crosses it within [tMin, tMax].
    bool hits(const BvhNode& node, float tMin, float tMax, float& tEntry) const {
        float t0 = tMin, t1 = tMax;
        for (int a = 0; a < 3; ++a) {
            float tl = (node.lo[a] - origin[a]) * invDir[a];
            float th = (node.hi[a] - origin[a]) * invDir[a];
            t0 = std::max(t0, std::min(tl, th));
            t1 = std::min(t1, std::max(tl, th));
        }
        // Widen the exit distance by the slab test's own rounding error (pbrt-v4, 1 + 2 gamma(3)).
        tEntry = t0;
        return t0 <= t1 * 1.0000004f;
    }
};

class Bvh {
public:
    static constexpr int maxLeafSize = 8;

    Bvh() = default;
    // Builds over `boxes`; primitive i is the one with boxes[i]. Empty boxes are left out.
    explicit Bvh(std::span<const Aabb> boxes);

    bool empty() const { return nodes_.empty(); }
    const std::vector<BvhNode>& nodes() const { return nodes_; }
    const std::vector<std::uint32_t>& primitives() const { return primitives_; }
    std::size_t memoryBytes() const { return nodes_.size() * sizeof(BvhNode) + primitives_.size() * sizeof(std::uint32_t); }

    // Nearest hit: `test(prim, tMax)` intersects primitive `prim` and, when it finds a hit closer
    // than tMax, lowers tMax and returns true. Children are visited nearest first, and boxes
    // beyond the current tMax are skipped.
    template <class Test>
    bool intersect(const Ray& ray, double tMin, double& tMax, Test&& test) const;

    // Any hit (shadow rays): stops at the first primitive for which `test(prim)` returns true.
    template <class Test>
    bool occluded(const Ray& ray, double tMin, double tMax, Test&& test) const;

private:
    std::vector<BvhNode> nodes_;
    std::vector<std::uint32_t> primitives_;
};

// The float distance beyond which a traversal culls boxes, for a hit limit t in double: float(t)
// widened by 1e-6 of itself (about eight float ulps), more than the rounding of a float slab
// test's entry distance, so a box the ray enters before t is never culled. (A float primitive
// test bounded by t needs no margin, only the rounding up of core/float_round.h's upperFloat.)
inline float cullDistance(double t) { return static_cast<float>(t) * 1.000001f; }

template <class Test>
bool Bvh::intersect(const Ray& ray, double tMin, double& tMax, Test&& test) const {
    if (nodes_.empty()) return false;
    const std::uint32_t start = 0;
    const BoxRay boxRay(ray);
    const float tMinF = static_cast<float>(tMin);
    float entry = 0;
    if (!boxRay.hits(nodes_[start], tMinF, cullDistance(tMax), entry)) return false;

    struct Pending { std::uint32_t node; float entry; };
    Pending stack[64];
    int top = 0;
    stack[top++] = {start, entry};
    bool found = false;
    while (top > 0) {
        const Pending item = stack[--top];
        if (item.entry > cullDistance(tMax)) continue;  // a closer hit was found meanwhile
        const BvhNode* node = &nodes_[item.node];
        while (true) {
            if (node->count > 0) {
                for (std::uint32_t k = 0; k < node->count; ++k)
                    found |= test(primitives_[node->offset + k], tMax);
                break;
            }
            const float tFar = cullDistance(tMax);
            float e0 = 0, e1 = 0;
            const std::uint32_t left = node->offset;
            const bool h0 = boxRay.hits(nodes_[left], tMinF, tFar, e0);
            const bool h1 = boxRay.hits(nodes_[left + 1], tMinF, tFar, e1);
            if (h0 && h1) {
                const bool leftFirst = e0 <= e1;
                stack[top++] = leftFirst ? Pending{left + 1, e1} : Pending{left, e0};
                node = &nodes_[leftFirst ? left : left + 1];
            } else if (h0) {
                node = &nodes_[left];
            } else if (h1) {
                node = &nodes_[left + 1];
            } else {
                break;
            }
        }
    }
    return found;
}

template <class Test>
bool Bvh::occluded(const Ray& ray, double tMin, double tMax, Test&& test) const {
    if (nodes_.empty()) return false;
    const BoxRay boxRay(ray);
    const float tMinF = static_cast<float>(tMin);
    const float tMaxF = cullDistance(tMax);
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    float entry = 0;
    while (top > 0) {
        const BvhNode& node = nodes_[stack[--top]];
        if (!boxRay.hits(node, tMinF, tMaxF, entry)) continue;
        if (node.count > 0) {
            for (std::uint32_t k = 0; k < node.count; ++k)
                if (test(primitives_[node.offset + k])) return true;
        } else {
            stack[top++] = node.offset + 1;
            stack[top++] = node.offset;
        }
    }
    return false;
}

}  // namespace raycast
