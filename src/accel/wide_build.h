// The builder of the 8-wide BVHs (the nodes of accel/wide_node.h): top-down binned SAH (Wald
// 2007) straight into wide nodes, each node splitting its largest child in two until it has
// eight (Embree's BVHBuilderBinnedSAH), in parallel on oneTBB (accel/wide_build.cpp). One
// builder for every tree of such nodes: the mesh's triangle BVH (accel/triangle_bvh.h), whose
// leaves are packs of eight triangles, and the scene's BVH over its objects
// (accel/scene_bvh.h), whose leaves are runs of a few objects. The tree knows primitives only
// as float boxes with an id; what a leaf holds is the caller's.
#pragma once

#include <immintrin.h>

#include <cmath>
#include <cstdint>
#include <functional>

#include "accel/page_array.h"
#include "accel/wide_node.h"

namespace raycast {

inline constexpr int wideBvhWidth = 8;
// A node's child: an inner node's index, a leaf's reference (leafBit | what the caller's leaf
// maker returned), or wideEmptyChild for an unused slot.
inline constexpr std::uint32_t wideLeafBit = 0x80000000u;
inline constexpr std::uint32_t wideEmptyChild = 0xffffffffu;

// Box with the w lanes ignored. lo is kept negated, so that growing is two max operations.
struct WideBox {
    __m128 negLo = _mm_set1_ps(-INFINITY);
    __m128 hi = _mm_set1_ps(-INFINITY);

    void grow(__m128 negLoOther, __m128 hiOther) {
        negLo = _mm_max_ps(negLo, negLoOther);
        hi = _mm_max_ps(hi, hiOther);
    }
    void grow(const WideBox& b) { grow(b.negLo, b.hi); }
    void growPoint(__m128 p) { grow(_mm_sub_ps(_mm_setzero_ps(), p), p); }
    __m128 lo() const { return _mm_sub_ps(_mm_setzero_ps(), negLo); }
    // Half the surface area; 0 for an empty box.
    float halfArea() const {
        alignas(16) float e[4];
        _mm_store_ps(e, _mm_max_ps(_mm_add_ps(hi, negLo), _mm_setzero_ps()));
        return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
    }
};

// A primitive's float bounds, negated low corner first; the id rides in the w lane of `hi`.
struct WidePrimRef {
    __m128 negLo, hi;

    // The box [lo, hi] (x, y, z in the first three lanes) of primitive `id`.
    static WidePrimRef of(__m128 lo, __m128 hi, std::uint32_t id) {
        WidePrimRef ref;
        // The centroid arithmetic sees the id lane too; 0 there keeps it a harmless number.
        ref.negLo = _mm_blend_ps(_mm_sub_ps(_mm_setzero_ps(), lo), _mm_setzero_ps(), 8);
        ref.hi = _mm_castsi128_ps(_mm_insert_epi32(_mm_castps_si128(hi), static_cast<int>(id), 3));
        return ref;
    }
    std::uint32_t id() const { return static_cast<std::uint32_t>(_mm_extract_ps(hi, 3)); }
    // Twice the box centre (the factor 2 is shared by all centroids, so it cancels in binning).
    __m128 centroid2() const { return _mm_sub_ps(hi, negLo); }
};
static_assert(sizeof(WidePrimRef) == 32);

// What a leaf holds: at most `size` primitives, which `make(refs, count)` stores wherever the
// tree keeps its leaves, returning the child reference (with wideLeafBit set) that names them.
// The SAH counts a leaf's cost in units of `size` primitives (a pack tested at once). `make` is
// called from several threads at once.
struct WideLeafMaker {
    std::size_t size;
    std::function<std::uint32_t(const WidePrimRef* refs, std::size_t count)> make;
};

// Writes the references of primitives [begin, end) to out[0, end - begin); called from several
// threads at once, on chunks of a few thousand.
using WideRefSource = std::function<void(std::size_t begin, std::size_t end, WidePrimRef* out)>;

// Builds the tree over primitives [0, count) into `nodes` and returns the root's reference: an
// inner node's index, a leaf's reference when count <= the leaf size, or wideEmptyChild when
// count is 0. Boxes and splits do not depend on the thread count.
std::uint32_t buildWideBvh(std::size_t count, const WideRefSource& refs, const WideLeafMaker& makeLeaf,
                           PageArray<WideNode>& nodes);

}  // namespace raycast
