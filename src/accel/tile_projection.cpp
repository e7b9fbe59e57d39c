#include "accel/tile_projection.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <sys/mman.h>

#include <new>

#include <tbb/parallel_for.h>

#include "accel/packet_queries.h"
#include "accel/wide_traverse.h"
#include "core/large_buffer_allocator.h"

namespace raycast {
namespace {

// Kinds asked here: those without an inner structure of their own whose hit does not depend on
// the bound it is searched within (see the header).
template <class Shape>
constexpr bool projectable = !hasInnerStructure<Shape> && packet_queries::packetExact<Shape>;

// The pixel columns (or rows) [first, last] whose squares hold an image-plane coordinate in
// [lo, hi], clipped to [begin, end), four lanes at once; empty (first > last) when none. The
// margin, 2^-20 of the coordinate and of a pixel, is far more than the rounding of the
// projection and of the camera's own mapping from a sample's coordinates to its ray (a few 2^-53
// of them). A NaN bound (an infinite one less its margin) gives the whole span: max and min
// answer their second operand when either is NaN.
void pixelSpans(__m256d lo, __m256d hi, int begin, int end, __m128i& first, __m128i& last) {
    const __m256d slack = _mm256_set1_pd(0x1p-20), one = _mm256_set1_pd(1);
    const __m256d absMask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
    lo = _mm256_sub_pd(lo, _mm256_mul_pd(slack, _mm256_add_pd(one, _mm256_and_pd(lo, absMask))));
    hi = _mm256_add_pd(hi, _mm256_mul_pd(slack, _mm256_add_pd(one, _mm256_and_pd(hi, absMask))));
    const __m256d b = _mm256_set1_pd(begin), e = _mm256_set1_pd(end);
    const __m256d f = _mm256_min_pd(_mm256_max_pd(_mm256_floor_pd(lo), b), e);
    const __m256d l = _mm256_max_pd(_mm256_min_pd(_mm256_floor_pd(hi), _mm256_sub_pd(e, one)), _mm256_sub_pd(b, one));
    first = _mm256_cvtpd_epi32(f);
    last = _mm256_cvtpd_epi32(l);
}

}  // namespace

TileProjection::TileProjection(const SceneAccel& accel, const PinholeProjection& camera, const TileLayout& tiles,
                               const Frustum& frustum, bool wanted, std::size_t mostPixelsPerPixel)
    : accel_(accel), camera_(camera), tiles_(tiles), mostPixelsPerPixel_(mostPixelsPerPixel) {
    const double w = length(camera.horizontal), h = length(camera.vertical);
    right_ = camera.horizontal / w;
    up_ = camera.vertical / h;
    halfWidth_ = 0.5 * w;
    halfHeight_ = 0.5 * h;
    // The binning's tile bounds (TileDivisor) hold for these tile sizes and pixel coordinates
    // only: a larger tile or picture goes the BVH's way.
    const bool inRange = tiles.size >= 1 && tiles.size <= TileDivisor::mostSize && camera.width <= TileDivisor::mostPixel &&
                         tiles.rowBegin >= 0 && tiles.rowEnd <= TileDivisor::mostPixel;
    if (inRange) {
        tilesX_ = (camera.width + tiles.size - 1) / tiles.size;
        tilesY_ = (tiles.rowEnd - tiles.rowBegin + tiles.size - 1) / tiles.size;
        tileOf_ = TileDivisor(tiles.size);
    }
    enabled_ = wanted && inRange && accel.boundedObjects().size() > SceneBvh::leafSize && w > 0 && h > 0 &&
               std::isfinite(w + h) && tilesX_ > 0 && tilesY_ > 0;
    forEachShapeType([&](auto type) {
        using Shape = typename decltype(type)::type;
        if (!projectable<Shape> && !accel.scene().of<Shape>().empty()) enabled_ = false;
    });
    if (enabled_) bin(frustum);
}

TileProjection::TileRect TileProjection::inTile(const Rect& rect, int tx, int ty) const {
    const int left = tx * tiles_.size;
    const int top = tiles_.rowBegin + ty * tiles_.size;
    return {static_cast<std::uint8_t>(std::max(rect.x0 - left, 0)), static_cast<std::uint8_t>(std::max(rect.y0 - top, 0)),
            static_cast<std::uint8_t>(std::min(rect.x1 - left, tiles_.size - 1)),
            static_cast<std::uint8_t>(std::min(rect.y1 - top, tiles_.size - 1))};
}

unsigned TileProjection::project(const LeafPack& pack, Rect (&rects)[leafPackWidth]) const {
    // The balls of the leaf's pre-test, widened by that test's own margin (accel/leaf_pack.h),
    // which is far more than the float centres and radii are off the objects' exact balls:
    // every sample whose ray an object's own test could hit has a ray that passes within this
    // radius of the centre, in front of the eye.
    const __m256d absMask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
    const __m256d zero = _mm256_setzero_pd();
    const __m256d centre[3] = {_mm256_cvtps_pd(_mm_load_ps(pack.x)), _mm256_cvtps_pd(_mm_load_ps(pack.y)),
                               _mm256_cvtps_pd(_mm_load_ps(pack.z))};
    const __m256d largest =
        _mm256_max_pd(_mm256_set1_pd(maxComponent(abs(camera_.eye))),
                      _mm256_max_pd(_mm256_and_pd(centre[0], absMask),
                                    _mm256_max_pd(_mm256_and_pd(centre[1], absMask), _mm256_and_pd(centre[2], absMask))));
    __m256d c[3];
    for (int a = 0; a < 3; ++a) c[a] = _mm256_sub_pd(centre[a], _mm256_set1_pd(camera_.eye[a]));
    const __m256d cLargest = _mm256_max_pd(_mm256_and_pd(c[0], absMask),
                                           _mm256_max_pd(_mm256_and_pd(c[1], absMask), _mm256_and_pd(c[2], absMask)));
    // In the camera's frame (right, up, look) a ball lies in the cube of side 2 r around
    // (X, Y, Z); a ray of direction (u, v, 1) meets the cube only where u lies between the least
    // and the greatest X / Z over it (and v so for Y / Z), when all of it is in front of the eye.
    // 2^-30 of the distance covers rounding the frame's coordinates.
    const __m256d r = _mm256_add_pd(
        _mm256_add_pd(_mm256_add_pd(_mm256_cvtps_pd(_mm_load_ps(pack.r)), _mm256_mul_pd(largest, _mm256_set1_pd(0x1p-16))),
                      _mm256_set1_pd(0x1p-60)),
        _mm256_mul_pd(cLargest, _mm256_set1_pd(0x1p-30)));
    const auto dot = [&](const Vec3& axis) {
        return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(c[0], _mm256_set1_pd(axis.x)), _mm256_mul_pd(c[1], _mm256_set1_pd(axis.y))),
                             _mm256_mul_pd(c[2], _mm256_set1_pd(axis.z)));
    };
    const __m256d X = dot(right_), Y = dot(up_), Z = dot(camera_.look);
    const __m256d near = _mm256_sub_pd(Z, r), far = _mm256_add_pd(Z, r);
    // Behind the eye, or not finite (inf - inf is NaN, and so is anything with a NaN).
    const __m256d sum = _mm256_add_pd(_mm256_add_pd(r, X), _mm256_add_pd(Y, Z));
    const __m256d ok = _mm256_and_pd(_mm256_cmp_pd(near, zero, _CMP_GT_OQ), _mm256_cmp_pd(_mm256_sub_pd(sum, sum), zero, _CMP_EQ_OQ));
    const unsigned behind = ~static_cast<unsigned>(_mm256_movemask_pd(ok)) & 0xf;
    // The least and greatest of (X -+ r) / Z over the cube's depths: over near where the
    // numerator is negative (positive) and over far otherwise.
    const auto lowest = [&](__m256d q) { return _mm256_div_pd(q, _mm256_blendv_pd(far, near, _mm256_cmp_pd(q, zero, _CMP_LT_OQ))); };
    const auto highest = [&](__m256d q) { return _mm256_div_pd(q, _mm256_blendv_pd(far, near, _mm256_cmp_pd(q, zero, _CMP_GT_OQ))); };
    const __m256d uLo = lowest(_mm256_sub_pd(X, r)), uHi = highest(_mm256_add_pd(X, r));
    const __m256d vLo = lowest(_mm256_sub_pd(Y, r)), vHi = highest(_mm256_add_pd(Y, r));
    // Image-plane coordinates: px = width (1/2 + u / |horizontal|), py = height (1/2 - v / |vertical|).
    const __m256d half = _mm256_set1_pd(0.5), width = _mm256_set1_pd(camera_.width), height = _mm256_set1_pd(camera_.height);
    const __m256d halfW = _mm256_set1_pd(halfWidth_), halfH = _mm256_set1_pd(halfHeight_);
    const auto px = [&](__m256d u) { return _mm256_mul_pd(width, _mm256_add_pd(half, _mm256_div_pd(_mm256_mul_pd(half, u), halfW))); };
    const auto py = [&](__m256d v) { return _mm256_mul_pd(height, _mm256_sub_pd(half, _mm256_div_pd(_mm256_mul_pd(half, v), halfH))); };
    __m128i x0, x1, y0, y1;
    pixelSpans(px(uLo), px(uHi), 0, camera_.width, x0, x1);
    pixelSpans(py(vHi), py(vLo), tiles_.rowBegin, tiles_.rowEnd, y0, y1);
    alignas(16) int spans[4][leafPackWidth];
    _mm_store_si128(reinterpret_cast<__m128i*>(spans[0]), x0);
    _mm_store_si128(reinterpret_cast<__m128i*>(spans[1]), x1);
    _mm_store_si128(reinterpret_cast<__m128i*>(spans[2]), y0);
    _mm_store_si128(reinterpret_cast<__m128i*>(spans[3]), y1);
    for (int k = 0; k < leafPackWidth; ++k) rects[k] = {spans[0][k], spans[2][k], spans[1][k], spans[3][k]};
    return behind;
}

void TileProjection::bin(const Frustum& frustum) {
    const SceneBvh& bvh = accel_.wideBvh();
    // The leaves whose boxes may meet the frustum.
    std::vector<std::uint32_t> leaves;
    std::uint32_t stack[wide_traverse::stackSize];
    int depth = 0;
    stack[depth++] = bvh.root();
    while (depth > 0) {
        const WideNode& node = bvh.node(stack[--depth]);
        for (unsigned mask = static_cast<unsigned>(frustum.mayOverlap8(node)); mask; mask &= mask - 1) {
            const std::uint32_t child = node.child[__builtin_ctz(mask)];
            if (child & wideLeafBit)
                leaves.push_back(child);
            else
                stack[depth++] = child;
        }
    }
    // In the order of the leaves' packs, which the build wrote in its order of the objects,
    // so that the passes below read them in the order they lie in memory: each leaf put in its
    // pack's place and the places compacted (every leaf has a pack of its own, and a leaf's
    // reference is never 0, having wideLeafBit). The bins' order does not change a sample's
    // answer (the nearest t, and whether two bounded objects share it), which matters: the
    // parallel build numbers the packs in the order its threads reach the leaves.
    {
        std::vector<std::uint32_t> byPack(bvh.packCount(), 0);
        for (std::uint32_t leaf : leaves) byPack[SceneBvh::packOf(leaf)] = leaf;
        std::erase(byPack, 0u);
        leaves.swap(byPack);
    }
    // Counting sort into the tiles' bins, in chunks of leaves whose number depends on the scene
    // alone, so the bins' order is the same for any number of threads: each chunk counts its
    // objects per tile, the counts become each chunk's first slot in each bin, and each chunk
    // then fills its slots. Each pass projects the chunk's leaves afresh (four balls at a time),
    // which costs less than writing the rectangles to fresh memory and reading them back.
    const std::size_t tileCount = static_cast<std::size_t>(tilesX_) * tilesY_;
    const std::size_t chunks = std::min<std::size_t>(64, leaves.size() / 4096 + 1);
    // The counts (4 MB each for the million-sphere cloud), and the bins below, are in huge pages:
    // this machine's transparent huge pages come only where asked for (`madvise`), and the
    // first touch of each 4 KiB page of fresh memory is slow on it (docs/speed.md, "First
    // touches of fresh memory").
    std::vector<std::size_t, LargeBufferAllocator<std::size_t>> slot(chunks * tileCount, 0);  // chunk c's count, then first slot, in tile t: [c * tileCount + t]
    std::vector<std::vector<std::uint32_t>> behind(chunks);
    std::vector<std::uint64_t, LargeBufferAllocator<std::uint64_t>> pixels(chunks * tileCount, 0);  // chunk c's objects' pixels in tile t, in the same layout
    // fn(tile, object, pack, lane, part) for each object of chunk c and each tile its rectangle
    // meets, `part` the rectangle's part in that tile (tile: tileCount, part unset, for an
    // object every sample may hit).
    const auto forEachBinned = [&](std::size_t c, auto&& fn) {
        for (std::size_t l = leaves.size() * c / chunks; l < leaves.size() * (c + 1) / chunks; ++l) {
            const LeafPack& pack = bvh.leafPack(leaves[l]);
            const auto ids = bvh.leafIds(leaves[l]);
            Rect rects[leafPackWidth];
            const unsigned behindEye = project(pack, rects);
            for (int k = 0; k < static_cast<int>(ids.size()); ++k) {
                const Rect& rect = rects[k];
                if (behindEye >> k & 1) {
                    fn(tileCount, ids[k], pack, k, TileRect{});
                    continue;
                }
                if (rect.x0 > rect.x1 || rect.y0 > rect.y1) continue;
                // A rectangle that meets the rows lies within the picture (pixelSpans): every
                // coordinate is one TileDivisor takes. The tiles' range once, not in each test.
                const int tx0 = tileOf_(rect.x0), tx1 = tileOf_(rect.x1);
                const int ty0 = tileOf_(rect.y0 - tiles_.rowBegin), ty1 = tileOf_(rect.y1 - tiles_.rowBegin);
                for (int ty = ty0; ty <= ty1; ++ty)
                    for (int tx = tx0; tx <= tx1; ++tx)
                        fn(static_cast<std::size_t>(ty) * tilesX_ + tx, ids[k], pack, k, inTile(rect, tx, ty));
            }
        }
    };
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
        forEachBinned(c, [&](std::size_t tile, std::uint32_t object, const LeafPack&, int, const TileRect& r) {
            if (tile == tileCount) {
                behind[c].push_back(object);
                return;
            }
            ++slot[c * tileCount + tile];
            pixels[c * tileCount + tile] += (r.x1 - r.x0 + 1) * (r.y1 - r.y0 + 1);
        });
    });
    for (const auto& objects : behind) everywhere_.insert(everywhere_.end(), objects.begin(), objects.end());
    if (everywhere_.size() > mostEverywhere) {
        enabled_ = false;
        everywhere_.clear();
        return;
    }
    binStart_.resize(tileCount + 1);
    binPixels_.assign(tileCount, 0);
    std::size_t total = 0;
    for (std::size_t t = 0; t < tileCount; ++t) {
        binStart_[t] = total;
        for (std::size_t c = 0; c < chunks; ++c) binPixels_[t] += pixels[c * tileCount + t];
        for (std::size_t c = 0; c < chunks; ++c) total += std::exchange(slot[c * tileCount + t], total);
    }
    binStart_[tileCount] = total;
    // Where most tiles would go the BVH's way, the whole pass does, without filling the bins.
    std::uint64_t covered = 0;
    for (std::uint64_t p : binPixels_) covered += p;
    if (covered > mostPixelsPerPixel_ * static_cast<std::uint64_t>(camera_.width) * (tiles_.rowEnd - tiles_.rowBegin)) {
        enabled_ = false;
        binStart_.clear();
        binPixels_.clear();
        everywhere_.clear();
        return;
    }
    const std::size_t quads = (total + leafPackWidth - 1) / leafPackWidth;
    {
        constexpr std::size_t hugePage = LargeBufferAllocator<Quad>::hugePage;
        const std::size_t bytes = std::max<std::size_t>(1, quads) * sizeof(Quad);
        const std::size_t align = bytes >= hugePage ? hugePage : alignof(Quad);
        const std::size_t rounded = (bytes + align - 1) / align * align;
        void* memory = std::aligned_alloc(align, rounded);
        if (!memory) throw std::bad_alloc();
        if (align == hugePage) ::madvise(memory, rounded, MADV_HUGEPAGE);  // a hint: failure only costs speed
        quads_.reset(static_cast<Quad*>(memory));  // Quad is trivial: its slots are written below
    }
    for (std::size_t s = total; s < quads * leafPackWidth; ++s) {  // the last quad's unused lanes
        Quad& q = quads_[s / leafPackWidth];
        const std::size_t lane = s % leafPackWidth;
        q.balls.x[lane] = q.balls.y[lane] = q.balls.z[lane] = q.balls.r[lane] = 0;
        q.object[lane] = 0;
        q.rect[lane] = {};
    }
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
        forEachBinned(c, [&](std::size_t tile, std::uint32_t object, const LeafPack& pack, int k, const TileRect& rect) {
            if (tile == tileCount) return;
            const std::size_t s = slot[c * tileCount + tile]++;
            Quad& q = quads_[s / leafPackWidth];
            const std::size_t lane = s % leafPackWidth;
            q.balls.x[lane] = pack.x[k];
            q.balls.y[lane] = pack.y[k];
            q.balls.z[lane] = pack.z[k];
            q.balls.r[lane] = pack.r[k];
            q.object[lane] = object;
            q.rect[lane] = rect;
        });
    });
}

bool TileProjection::nearestHits(int x0, int y0, int x1, int y1, std::span<const Ray> rays, int samplesPerPixel,
                                 std::span<Hit> hits, std::span<Answer> answers, Buffers& buffers,
                                 TraversalScratch& scratch) const {
    const std::size_t tile =
        static_cast<std::size_t>((y0 - tiles_.rowBegin) / tiles_.size) * tilesX_ + x0 / tiles_.size;
    const std::size_t begin = binStart_[tile], end = binStart_[tile + 1];
    const std::size_t count = rays.size();
    const int width = x1 - x0;
    const std::size_t tilePixels = static_cast<std::size_t>(width) * (y1 - y0);
    if (count != tilePixels * samplesPerPixel) return false;
    if (binPixels_[tile] + everywhere_.size() * tilePixels > mostPixelsPerPixel_ * tilePixels) return false;

    // Unbounded objects first, in their order, as SceneAccel::intersect asks them.
    buffers.packRays.resize(count);
    buffers.nearest.assign(count, Nearest::none);
    for (std::size_t i = 0; i < count; ++i) {
        answers[i] = Answer::missed;
        buffers.packRays[i] = PackRay(rays[i]);
        for (std::uint32_t object : accel_.unboundedObjects()) {
            SurfaceHit candidate;
            const double bound = answers[i] == Answer::found ? hits[i].surface.t : INFINITY;
            if (!accel_.intersectObject(object, rays[i], 0.0, bound, candidate, scratch)) continue;
            hits[i] = {candidate, object};
            answers[i] = Answer::found;
        }
    }

    // Sample i's test of bounded object `object`: its hit replaces an unbounded one's only when
    // strictly nearer (the BVH path asks it with the unbounded hit's t as its bound), and meets
    // another bounded one's at the same t as a tie.
    const auto test = [&](std::size_t i, std::uint32_t object) {
        const bool had = answers[i] == Answer::found;
        const double t = hits[i].surface.t;
        const bool bounded = buffers.nearest[i] != Nearest::none;
        SurfaceHit candidate;
        if (!accel_.intersectObject(object, rays[i], 0.0, !had ? INFINITY : bounded ? std::nextafter(t, INFINITY) : t,
                                    candidate, scratch))
            return;
        if (had && candidate.t == t) {
            buffers.nearest[i] = Nearest::tied;
            return;
        }
        hits[i] = {candidate, object};
        answers[i] = Answer::found;
        buffers.nearest[i] = Nearest::bounded;
    };
    for (std::uint32_t object : everywhere_)
        for (std::size_t i = 0; i < count; ++i) test(i, object);
    for (std::size_t s = begin; s < end; ++s) {
        const Quad& q = quads_[s / leafPackWidth];
        const int lane = static_cast<int>(s % leafPackWidth);
        const TileRect& rect = q.rect[lane];
        for (int y = rect.y0; y <= rect.y1; ++y)
            for (int x = rect.x0; x <= rect.x1; ++x) {
                const std::size_t first = (static_cast<std::size_t>(y) * width + x) * samplesPerPixel;
                for (std::size_t i = first; i < first + samplesPerPixel; ++i)
                    if (buffers.packRays[i].candidates(q.balls, leafPackWidth) >> lane & 1) test(i, q.object[lane]);
            }
    }
    for (std::size_t i = 0; i < count; ++i)
        if (buffers.nearest[i] == Nearest::tied) answers[i] = Answer::undecided;
    return true;
}

}  // namespace raycast
