// The scene's BVH over its bounded objects: the 8-wide tree of the mesh's triangle BVH (the same
// builder, accel/wide_build.h, and the same node test and traversal, accel/wide_traverse.h). A
// tile's rays enter it where its frustum does (wide_traverse::entryFor), through a synthetic
// node of up to eight subtrees.
//
// Why not the binary Bvh it replaces: per ray, one AVX2 slab test covers eight children, where
// the binary tree tested two boxes per node in 32-byte nodes (figures in docs/speed.md, "Many
// objects"). Leaves are packs of up to four objects (accel/leaf_pack.h): one SSE test of the
// ray against the four objects' bounding balls, in one cache line, and the objects' own
// double-precision tests only for the candidates it leaves, which are tested in the leaf's order.
// With leaves of one object, a tree of 1,000,000 small spheres had 300,000 nodes (76 MB) and
// every leaf reached its object through two arrays.
//
// The objects' boxes are in double; their float copies are rounded outwards with a margin
// (core/float_round.h's outwardLower and outwardUpper), and the traversal culls by the float
// cullDistance of the double hit distance, so a box is never culled while the double-precision
// object test would still find a hit in it; the pre-test is as conservative (accel/leaf_pack.h).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "accel/bvh.h"
#include "accel/frustum.h"
#include "accel/leaf_pack.h"
#include "accel/page_array.h"
#include "accel/tile_entry.h"
#include "accel/wide_traverse.h"
#include "core/aabb.h"
#include "core/ball.h"
#include "core/ray.h"

namespace raycast {

class SceneBvh {
public:
    static constexpr std::size_t leafSize = leafPackWidth;
    // A leaf child is wideLeafBit | (count - 1) << countShift | pack: the pack's first `count`
    // lanes, the objects leafIds(ref).
    static constexpr int countShift = 28;
    static constexpr std::size_t maxPrimitives = (std::size_t{1} << countShift) - 8;

    SceneBvh() = default;
    // Builds over `boxes` (finite, not empty); the leaves name the primitive with boxes[i] by
    // ids[i], or by i when `ids` is empty. balls[i] holds primitive i for the leaves' pre-test
    // (when `balls` is empty, the ball around its box). Throws std::length_error beyond
    // maxPrimitives.
    SceneBvh(std::span<const Aabb> boxes, std::span<const std::uint32_t> ids, std::span<const Ball> balls = {});

    bool empty() const { return root_ == wideEmptyChild; }
    // The root's reference: node 0 (a tree of one leaf has a node of one slot above it), or
    // wideEmptyChild for an empty tree.
    std::uint32_t root() const { return root_; }
    std::size_t nodeCount() const { return nodeCount_; }
    // The leaves' packs: each leaf has one of its own, packOf(ref) in [0, packCount()).
    std::size_t packCount() const { return packCount_; }
    const WideNode& node(std::size_t i) const { return nodes_[i]; }
    // The ids of the primitives of leaf `ref` (a leaf child of a node), in the order they are tested.
    std::span<const std::uint32_t> leafIds(std::uint32_t ref) const {
        return {ids_[packOf(ref)].data(), countOf(ref)};
    }
    // The pre-test balls of leaf `ref`'s primitives, lane k for leafIds(ref)[k].
    const LeafPack& leafPack(std::uint32_t ref) const { return packs_[packOf(ref)]; }
    std::size_t memoryBytes() const { return nodeCount_ * sizeof(WideNode) + packCount_ * (sizeof(LeafPack) + sizeof(Ids)); }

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
    static std::uint32_t packOf(std::uint32_t ref) { return ref & ((1u << countShift) - 1); }
    static std::uint32_t countOf(std::uint32_t ref) { return ((ref & ~wideLeafBit) >> countShift) + 1; }
    // fn(id) for each primitive of leaf `ref` that the pre-test leaves, in lane order, until fn
    // returns true; true when one did.
    template <class Fn>
    bool forCandidates(std::uint32_t ref, const PackRay& ray, Fn&& fn) const {
        const std::uint32_t pack = packOf(ref);
        for (unsigned lanes = ray.candidates(packs_[pack], countOf(ref)); lanes; lanes &= lanes - 1)
            if (fn(ids_[pack][__builtin_ctz(lanes)])) return true;
        return false;
    }
    // forCandidates for a packet: fn(id, lanes) for each primitive of leaf `ref` in lane order,
    // `lanes` the rays of `in` whose pre-test leaves it (none: not called), so that each ray
    // meets its candidates in the order its single-ray query does.
    template <class Fn>
    void forPacketCandidates(std::uint32_t ref, const PackRay* rays, unsigned in, Fn&& fn) const {
        const std::uint32_t pack = packOf(ref);
        const unsigned count = countOf(ref);
        unsigned raysOf[leafPackWidth] = {};
        for (unsigned a = in; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            for (unsigned c = rays[i].candidates(packs_[pack], count); c; c &= c - 1) raysOf[__builtin_ctz(c)] |= 1u << i;
        }
        for (unsigned k = 0; k < count; ++k)
            if (raysOf[k]) fn(ids_[pack][k], raysOf[k]);
    }
    const WideNode* nodes() const { return nodes_.data(); }

private:

    using Ids = std::array<std::uint32_t, leafPackWidth>;
    PageArray<WideNode> nodes_;
    std::size_t nodeCount_ = 0;
    PageArray<LeafPack> packs_;
    PageArray<Ids> ids_;
    std::size_t packCount_ = 0;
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
    const PackRay packRay(ray);
    wide_traverse::closest(nodes_.data(), r, static_cast<float>(tMin), tFar, entryNode, start, [&](std::uint32_t ref) {
        forCandidates(ref, packRay, [&](std::uint32_t prim) {
            if (test(prim, tMax)) {
                found = true;
                tFar = cullDistance(tMax);
            }
            return false;
        });
    });
    return found;
}

// Any hit, boxes in the order of their slots (wide_traverse::any): the answer is whether some
// primitive the boxes within [tMin, tMax] lead to blocks, the same whichever is tested first, so
// the nearest-first walk's sorting and stack of entry distances are not needed; in the million-
// sphere cloud this walk takes 8.6% fewer of the shadow rays' instructions (docs/speed.md,
// twelfth session). Shadow rays through transmissive surfaces do not come here: they multiply
// the transmittances of the surfaces nearest first (Shader::visibility, by intersectInside).
template <class Test>
bool SceneBvh::occluded(const Ray& ray, double tMin, double tMax, Test&& test) const {
    if (root_ == wideEmptyChild) return false;
    const WideRay r = wideRay(ray);
    const PackRay packRay(ray);
    return wide_traverse::any(nodes_.data(), r, static_cast<float>(tMin), cullDistance(tMax), root_,
                              [&](std::uint32_t ref) { return forCandidates(ref, packRay, test); });
}

}  // namespace raycast
