// Primary hits by projection: a tile's nearest hits found object by object, as rasterization
// does, rather than ray by ray (the course notes' contrast of rasterization with ray casting).
// Once per pass, the scene BVH is traversed with the frustum of the picture (accel/frustum.h)
// down to its leaves, and each bounded object there is projected, by its leaf's pre-test ball
// (accel/leaf_pack.h), to the rectangle of pixels whose samples it may cover, and binned into
// the tiles that rectangle meets (a tiled rasterizer's binning pass). A tile then gives only
// the samples of each binned object's rectangle that object's own test
// (SceneAccel::intersectObject, the test the BVH's leaves make), keeping the nearest hit of each
// sample as a depth buffer does. Among many small objects that most rays pass by (a particle
// cloud), a ray through the BVH visits tens of leaves to hit nothing, where here each object
// meets the one or two pixels it covers (figures in docs/speed.md, "Many objects").
//
// Each sample's hit is the BVH's, t and surface bit for bit: the BVH's answer is the nearest of
// the objects' own hits (its box culling and leaf pre-test are conservative, accel/scene_bvh.h),
// the objects of the kinds asked here find a hit that does not depend on the bound they are
// searched within (packet_queries::packetExact), and every object whose test could hit a
// sample is tested with it (the rectangle is conservative, tile_projection.cpp). Unbounded
// objects are tested first for every sample, as the BVH path does, so a bounded object must
// be strictly nearer to win. Where two bounded objects hit a sample at exactly the same t, the
// BVH's answer depends on its order of visiting them: such a sample is left `undecided`, for
// the caller to trace through the BVH.
//
// A tile goes the BVH's way (nearestHits answers false) where its objects' rectangles cover its
// pixels many times over (its depth complexity): deep, dense scenes, in which the BVH's
// front-to-back traversal stops early. A scene goes the BVH's way when it has an object of a
// kind with an inner structure (meshes, blobs, CSG: their own trees already serve rays), when
// its queries skip the BVH (a lone object, a few listed ones), or when many objects reach behind
// the eye (each would be tested everywhere).
#pragma once

#include <array>
#include <cstdlib>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "accel/frustum.h"
#include "accel/leaf_pack.h"
#include "accel/scene_accel.h"

namespace raycast {

// The pinhole camera's rays: the sample at image-plane point (px, py), in pixels from the
// top-left corner, has the direction look + (px / width - 0.5) horizontal + (0.5 - py / height)
// vertical from `eye`, three mutually orthogonal vectors (look of length 1).
struct PinholeProjection {
    Vec3 eye, look, horizontal, vertical;
    int width = 0, height = 0;
};

// The tiles of the picture's rows [rowBegin, rowEnd): squares of `size` pixels in row-major
// order from (0, rowBegin), the last column and row cut to the picture.
struct TileLayout {
    int size = 16;
    int rowBegin = 0, rowEnd = 0;
};

// Division of a pixel coordinate by the tile size without a divide instruction (the binning
// asks it four times for each of a million objects, twice: 32-bit idiv takes 10 to 14 cycles on
// this host's cores): floor(n / d) = (n ceil(2^32 / d)) >> 32 for 0 <= n < 2^24 and
// 1 <= d <= 256. With m = ceil(2^32 / d) = 2^32 / d + e, 0 <= e < 1, the product is
// 2^32 (n / d + n e 2^-32), and n e 2^-32 < 2^24 2^-32 = 2^-8 <= 1 / d, while n / d falls
// short of the next integer by at least 1 / d: the floor is n / d's.
class TileDivisor {
public:
    static constexpr int mostPixel = (1 << 24) - 1;
    static constexpr int mostSize = 256;
    explicit TileDivisor(int size) : m_(((std::uint64_t{1} << 32) + static_cast<std::uint64_t>(size) - 1) / static_cast<std::uint64_t>(size)) {}
    // pixel / size, for 0 <= pixel <= mostPixel and 1 <= size <= mostSize (TileProjection's
    // constructor turns the projection off outside them).
    int operator()(int pixel) const { return static_cast<int>((static_cast<std::uint64_t>(pixel) * m_) >> 32); }

private:
    std::uint64_t m_;
};

class TileProjection {
public:
    static constexpr std::size_t defaultMostPixelsPerPixel = 4;  // see the constructor
    // The samples' answers.
    enum class Answer : std::uint8_t { missed, found, undecided };
    // What a sample's nearest hit so far is: none or an unbounded object's, a bounded object's,
    // or two bounded objects' at one t.
    enum class Nearest : std::uint8_t { none, bounded, tied };
    // A thread's buffers, kept from tile to tile.
    struct Buffers {
        std::vector<PackRay> packRays;  // the samples' rays for the pre-test
        std::vector<Nearest> nearest;
    };

    // Bins the objects that `frustum`, the pyramid of the tiles' rays, holds; with `wanted`
    // false (a camera the projection does not describe), or a scene it does not take, nothing
    // is binned and enabled() is false. Keeps a reference to `accel`, which must outlive this.
    // A tile goes the BVH's way when its objects' rectangles cover each of its pixels more than
    // `mostPixelsPerPixel` times on average (its depth complexity): there the projection tests
    // every object on each pixel it covers, where the BVH's rays stop at their first hits.
    TileProjection(const SceneAccel& accel, const PinholeProjection& camera, const TileLayout& tiles,
                   const Frustum& frustum, bool wanted, std::size_t mostPixelsPerPixel = defaultMostPixelsPerPixel);

    bool enabled() const { return enabled_; }

    // The nearest hits (0 < t) of the primary rays of the tile whose first pixel is (x0, y0):
    // its pixels [x0, x1) x [y0, y1), row by row, each with `samplesPerPixel` consecutive rays
    // in `rays`, whose image-plane points lie in their pixel's square. answers[i] says whether
    // rays[i] hit (hits[i] set) or is undecided. False, with nothing set, where the tile goes
    // the BVH's way.
    bool nearestHits(int x0, int y0, int x1, int y1, std::span<const Ray> rays, int samplesPerPixel,
                     std::span<Hit> hits, std::span<Answer> answers, Buffers& buffers,
                     TraversalScratch& scratch) const;

    // A scene goes the BVH's way when more objects than this reach behind the eye.
    static constexpr std::size_t mostEverywhere = 64;

private:
    // Pixels [x0, x1] x [y0, y1] (inclusive) of the picture.
    struct Rect {
        int x0, y0, x1, y1;
    };
    // A rectangle's part in one tile, relative to the tile's first pixel.
    struct TileRect {
        std::uint8_t x0, y0, x1, y1;
    };
    // Four binned objects: their pre-test balls, ids and rectangles in their tiles.
    struct Quad {
        LeafPack balls;
        std::array<std::uint32_t, leafPackWidth> object;
        std::array<TileRect, leafPackWidth> rect;
    };
    // The rectangles of pixels whose samples' rays may meet the balls of the four lanes of
    // `pack`, four at a time (AVX2); bit k of the answer set when lane k's ball reaches behind
    // the eye (or cannot be projected): every sample's ray may meet it. An empty rectangle
    // (x0 > x1 or y0 > y1) meets no pixel of the picture's rows.
    unsigned project(const LeafPack& pack, Rect (&rects)[leafPackWidth]) const;
    // The part of `rect` in the tile of column tx and row ty (which it meets).
    TileRect inTile(const Rect& rect, int tx, int ty) const;
    void bin(const Frustum& frustum);

    const SceneAccel& accel_;
    PinholeProjection camera_;
    TileLayout tiles_;
    TileDivisor tileOf_{1};  // tiles_.size's
    int tilesX_ = 0, tilesY_ = 0;
    Vec3 right_, up_;  // unit vectors along horizontal and vertical
    double halfWidth_ = 0, halfHeight_ = 0;  // |horizontal| / 2, |vertical| / 2
    std::size_t mostPixelsPerPixel_;
    bool enabled_ = false;
    std::vector<std::size_t> binStart_;  // tile t's objects are slots [binStart_[t], binStart_[t + 1])
    std::vector<std::uint64_t> binPixels_;  // the pixels of tile t's objects' rectangles in it
    struct Free {
        void operator()(void* p) const noexcept { std::free(p); }
    };
    // Slot s is lane s % 4 of quads_[s / 4]; left unset before binning fills it (tens of MB, in
    // transparent huge pages: see bin()).
    std::unique_ptr<Quad[], Free> quads_;
    std::vector<std::uint32_t> everywhere_;  // objects tested by every sample
};

}  // namespace raycast
