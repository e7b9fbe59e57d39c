// The scene's BVH over its bounded objects: the 8-wide tree of the mesh's triangle BVH (the same
// builder, accel/wide_build.h, and the same node test and traversal, accel/wide_traverse.h). A
// tile's rays enter it where its frustum does (wide_traverse::entryFor), through a synthetic
// node of up to eight subtrees. Leaves hold the objects' ids themselves (SceneAccel's object
// indices), so that a leaf test reaches the object without going through another array.
//
// Why not the binary Bvh it replaces: per ray, one AVX2 slab test covers eight children, where
// the binary tree tested two boxes per node in 32-byte nodes (figures in docs/speed.md, "Many
// objects"). Why leaves of one object: the objects are tested one by one in double precision,
// and leaves of two or four made a ray test more objects than the node tests they spared (2.4x
// slower at 1,000,000 spheres with four). Leaves of several objects of a kind pay once their
// test is one SIMD test of several, which must round as the one-by-one test does for the
// pictures to stay the same (not done: GCC contracts products and sums into FMAs in C++, so a
// vector copy of the sphere test is not guaranteed to round alike).
//
// The objects' boxes are in double; their float copies are rounded outwards with a margin
// (core/float_round.h's outwardLower and outwardUpper), and the traversal culls by the float
// cullDistance of the double hit distance, so a box is never culled while the double-precision
// object test would still find a hit in it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "accel/bvh.h"
#include "accel/frustum.h"
#include "accel/page_array.h"
#include "accel/tile_entry.h"
#include "accel/wide_traverse.h"
#include "core/aabb.h"
#include "core/ray.h"

namespace raycast {

class SceneBvh {
public:
    static constexpr std::size_t leafSize = 1;
    // A leaf child is wideLeafBit | (count - 1) << countShift | first: primitives()[first, first + count).
    static constexpr int countShift = 28;
    static constexpr std::size_t maxPrimitives = (std::size_t{1} << countShift) - 8;

    SceneBvh() = default;
    // Builds over `boxes` (finite, not empty); the leaves name the primitive with boxes[i] by
    // ids[i], or by i when `ids` is empty. Throws std::length_error beyond maxPrimitives.
    SceneBvh(std::span<const Aabb> boxes, std::span<const std::uint32_t> ids);

    bool empty() const { return root_ == wideEmptyChild; }
    // The root's reference: node 0 (a tree of one leaf has a node of one slot above it), or
    // wideEmptyChild for an empty tree.
    std::uint32_t root() const { return root_; }
    std::size_t nodeCount() const { return nodeCount_; }
    const WideNode& node(std::size_t i) const { return nodes_[i]; }
    // The primitives' ids in leaf order: each leaf's are consecutive.
    const std::vector<std::uint32_t>& primitives() const { return primitives_; }
    std::size_t memoryBytes() const { return nodeCount_ * sizeof(WideNode) + primitives_.size() * sizeof(std::uint32_t); }

    // Where the rays inside `frustum` begin: wide_traverse::entryFor's answer, with the root as 0.
    TileEntry entryFor(const Frustum& frustum) const;

    // Nearest hit: `test(id, tMax)` intersects the primitive of that id and, when it finds a hit closer
    // than tMax, lowers tMax and returns true. Boxes beyond the current tMax are skipped. The
    // traversal begins at `entry` (entryFor's, or rootEntry).
    template <class Test>
    bool intersect(const Ray& ray, double tMin, double& tMax, Test&& test, const TileEntry& entry = rootEntry) const;

    // Any hit (shadow rays): stops at the first primitive for which `test(id)` returns true.
    template <class Test>
    bool occluded(const Ray& ray, double tMin, double tMax, Test&& test) const;

    // The ray as the node test takes it, and fn(id) for each primitive of the leaf `ref`: the
    // single-ray queries' steps, which the packet queries (accel/scene_bvh_packet.h) share.
    static WideRay wideRay(const Ray& ray) {
        float org[3], dir[3];
        for (int a = 0; a < 3; ++a) {
            org[a] = static_cast<float>(ray.origin[a]);
            dir[a] = static_cast<float>(ray.dir[a]);
        }
        return WideRay(org, dir);
    }
    template <class Fn>
    void forLeaf(std::uint32_t ref, Fn&& fn) const {
        const std::uint32_t first = ref & ((1u << countShift) - 1);
        const std::uint32_t count = ((ref & ~wideLeafBit) >> countShift) + 1;
        for (std::uint32_t k = first; k < first + count; ++k) fn(primitives_[k]);
    }
    const WideNode* nodes() const { return nodes_.data(); }

private:

    PageArray<WideNode> nodes_;
    std::size_t nodeCount_ = 0;
    std::vector<std::uint32_t> primitives_;
    std::uint32_t root_ = wideEmptyChild;
};

template <class Test>
bool SceneBvh::intersect(const Ray& ray, double tMin, double& tMax, Test&& test, const TileEntry& entry) const {
    if (entry.ref == TileEntry::nothing || root_ == wideEmptyChild) return false;
    const WideRay r = wideRay(ray);
    float tFar = cullDistance(tMax);
    bool found = false;
    const WideNode* entryNode = entry.ref == TileEntry::synthetic ? &entry.node : nullptr;
    const std::uint32_t start = entry.ref == 0 ? root_ : entry.ref;
    wide_traverse::closest(nodes_.data(), r, static_cast<float>(tMin), tFar, entryNode, start, [&](std::uint32_t ref) {
        forLeaf(ref, [&](std::uint32_t prim) {
            if (test(prim, tMax)) {
                found = true;
                tFar = cullDistance(tMax);
            }
        });
    });
    return found;
}

template <class Test>
bool SceneBvh::occluded(const Ray& ray, double tMin, double tMax, Test&& test) const {
    const WideRay r = wideRay(ray);
    return wide_traverse::any(nodes_.data(), r, static_cast<float>(tMin), cullDistance(tMax), root_, [&](std::uint32_t ref) {
        bool hit = false;
        forLeaf(ref, [&](std::uint32_t prim) { hit = hit || test(prim); });
        return hit;
    });
}

}  // namespace raycast
