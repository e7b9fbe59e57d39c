// The triangle BVH's primitives and leaves for the 8-wide builder (accel/wide_build.h): each
// triangle's float box, and leaves of one TrianglePack whose unused lanes repeat the last
// triangle.
#include <algorithm>
#include <atomic>

#include "accel/triangle_bvh.h"
#include "accel/wide_build.h"

namespace raycast {

static_assert(TriangleBvh::leafBit == wideLeafBit && TriangleBvh::emptyChild == wideEmptyChild &&
              TriangleBvh::width == wideBvhWidth);

TriangleBvh::TriangleBvh(const MeshGeometry& mesh) {
    const std::size_t n = mesh.triangleCount();
    if (n == 0) return;
    packs_ = PageArray<TrianglePack>(n);
    std::atomic<std::uint32_t> nextPack{0};
    const auto refs = [&](std::size_t begin, std::size_t end, WidePrimRef* out) {
        for (std::size_t i = begin; i < end; ++i) {
            const std::uint32_t* idx = &mesh.indices[3 * i];
            __m128 lo = _mm_set1_ps(INFINITY), hi = _mm_set1_ps(-INFINITY);
            for (int k = 0; k < 3; ++k) {
                const Float3& p = mesh.positions[idx[k]];
                const __m128 v = _mm_setr_ps(p.x, p.y, p.z, 0);
                lo = _mm_min_ps(lo, v);
                hi = _mm_max_ps(hi, v);
            }
            *out++ = WidePrimRef::of(lo, hi, static_cast<std::uint32_t>(i));
        }
    };
    const WideLeafMaker leaves{leafSize, [&](const WidePrimRef* refs, std::size_t count) {
        const std::uint32_t index = nextPack.fetch_add(1);
        TrianglePack& pack = packs_[index];
        for (int lane = 0; lane < TrianglePack::lanes; ++lane) {
            const std::uint32_t triangle = refs[std::min<std::size_t>(lane, count - 1)].id();  // repeat the last triangle
            pack.id[lane] = triangle;
            for (int vertex = 0; vertex < 3; ++vertex) {
                const Float3& p = mesh.positions[mesh.indices[3 * std::size_t{triangle} + vertex]];
                for (int a = 0; a < 3; ++a) pack.v[vertex][a][lane] = p[a];
            }
        }
        return leafBit | index;
    }};
    root_ = buildWideBvh(n, refs, leaves, nodes_);
    packs_.trim(nextPack.load());
}

}  // namespace raycast
