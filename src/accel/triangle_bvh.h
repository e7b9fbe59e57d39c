// The BVH of one mesh's triangles: 8-wide nodes tested with AVX2 and leaves of one
// TrianglePack (eight triangles) tested with the watertight algorithm in AVX2
// (geometry/watertight_triangle.h).
//
// Why 8-wide: a single ray visits about a third as many nodes as in a binary tree, and one AVX2
// slab test covers all eight children in about the time of one binary node; this is Embree's
// layout for single rays on AVX2 (Wald et al., "Embree: A Kernel Framework for Efficient CPU
// Ray Tracing", 2014). Figures in docs/meshes.md.
//
// Built by the 8-wide builder of accel/wide_build.h (binned SAH straight into wide nodes, in
// parallel on oneTBB), so no binary tree is ever stored, and traversed by accel/wide_traverse.h.
//
// Everything is in the mesh's own float coordinates. The float slab test is made conservative
// (Ize, "Robust BVH Ray Traversal", JCGT 2013): boxes are exact float bounds of float vertices
// and exit distances are widened by 1 + 2 gamma(3), so a box is never culled while the exact
// ray still meets it; with the watertight triangle test, no ray slips through the mesh.
#pragma once

#include <cstdint>

#include "accel/frustum.h"
#include "accel/page_array.h"
#include "accel/tile_entry.h"
#include "geometry/mesh_geometry.h"
#include "geometry/watertight_triangle.h"

namespace raycast {

struct TriangleHit {
    float t;
    float u, v;               // barycentric weights of the triangle's vertices 1 and 2
    std::uint32_t triangle;   // index into the mesh's triangles
    std::uint32_t slot;       // pack index * TrianglePack::lanes + lane: where the leaf holds its vertices
};

class TriangleBvh {
public:
    static constexpr std::uint32_t leafBit = 0x80000000u;
    static constexpr std::uint32_t emptyChild = 0xffffffffu;
    static constexpr int width = 8;
    static constexpr int leafSize = TrianglePack::lanes;  // triangles per leaf: one pack

    TriangleBvh() = default;
    explicit TriangleBvh(const MeshGeometry& mesh);  // built in parallel on oneTBB

    // Nearest triangle hit with tMin < t < tMax, in the mesh's coordinates; `dir` need not be unit.
    // From the root, or from entryFor's answer for a bundle holding the ray.
    bool intersect(const float origin[3], const float dir[3], float tMin, float tMax, TriangleHit& hit) const;
    bool intersect(const float origin[3], const float dir[3], float tMin, float tMax, TriangleHit& hit,
                   const TileEntry& start) const;
    // Up to eight subtrees that together hold every box the rays inside `frustum`, given in the
    // mesh's coordinates and rounded to float, may meet (accel/wide_entry.cpp): ref is
    // emptyChild when there are none, the leaf when there is one (root() when the tree is one
    // leaf), else TileEntry::synthetic with a node whose slots hold them.
    TileEntry entryFor(const Frustum& frustum) const;
    // Whether any triangle lies on the ray with tMin < t < tMax; stops at the first found.
    bool occluded(const float origin[3], const float dir[3], float tMin, float tMax) const;

    // Packets of up to eight rays (accel/wide_frustum_traverse.h): the queries above for the rays
    // set in `active` (ray i from origin[i] along dir[i], within (tMin, tMax[i])), each ray's
    // answer the single-ray query's, from the root or from entryFor's answer `start` for a bundle
    // holding the rays. The rays that found a hit (hits[i] set), or that are blocked.
    unsigned intersect8(const float (*origin)[3], const float (*dir)[3], unsigned active, float tMin,
                        const float (&tMax)[8], TriangleHit (&hits)[8], const TileEntry* start = nullptr) const;
    unsigned occluded8(const float (*origin)[3], const float (*dir)[3], unsigned active, float tMin,
                       const float (&tMax)[8]) const;

    std::size_t nodeCount() const { return nodes_.size(); }
    std::size_t packCount() const { return packs_.size(); }
    std::size_t memoryBytes() const { return nodes_.size() * sizeof(WideNode) + packs_.size() * sizeof(TrianglePack); }
    const WideNode& node(std::size_t i) const { return nodes_[i]; }
    const TrianglePack& pack(std::size_t i) const { return packs_[i]; }
    std::uint32_t root() const { return root_; }

private:
    // The traversal, beginning with `entryNode` when given, else at `start`.
    bool intersectFrom(const float origin[3], const float dir[3], float tMin, float tMax, TriangleHit& hit,
                       const WideNode* entryNode, std::uint32_t start) const;

    PageArray<WideNode> nodes_;  // a child is an inner node index, leafBit | pack index, or emptyChild
    PageArray<TrianglePack> packs_;
    std::uint32_t root_ = emptyChild;
};

}  // namespace raycast
