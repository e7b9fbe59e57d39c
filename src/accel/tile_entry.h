// Where a tile's primary rays begin their traversal, found once per tile from its frustum
// (entry-point search, Reshetov, Soupikov and Hurley 2005, "Multi-level ray tracing algorithm";
// docs/meshes.md, "Tiles"): a node of the acceleration structure, or, in a mesh's 8-wide BVH,
// a synthetic node whose slots hold up to eight subtrees the frustum may meet. The synthetic
// node lets the rays skip every level above those subtrees, where a single entry node must
// be an ancestor of all of them. 320 bytes: pass it by reference.
#pragma once

#include <cstdint>

#include "accel/wide_node.h"

namespace raycast {

struct TileEntry {
    static constexpr std::uint32_t nothing = 0xffffffffu;    // no ray of the tile can hit anything
    static constexpr std::uint32_t synthetic = 0xfffffffeu;  // begin by testing `node`

    // The structure's node reference (SceneAccel: 0 is the root), `nothing` or `synthetic`.
    std::uint32_t ref = 0;
    WideNode node{};  // read only when ref == synthetic
};

// Any ray's entry: the root. Default arguments name it, so that no call builds a temporary.
inline constexpr TileEntry rootEntry{};

}  // namespace raycast
