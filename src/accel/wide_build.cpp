// Top-down binned-SAH construction of the 8-wide BVHs (wide_build.h): the mesh's triangle BVH
// and the scene's BVH over its objects.
//
// Primitive references are 32-byte float boxes (SSE min/max); a node's split is chosen over up
// to 32 bins on each of the three axes in one pass (Wald 2007), with leaf costs counted in
// leaves of the tree's leaf size so that the SAH prefers full leaves; the partition then only sorts the references
// and gathers the halves' centroid bounds, their bounds being unions of bins. A wide node is
// made by splitting its largest child until it has eight (Embree's BVHBuilderBinnedSAH).
// Children larger than parallelGrain are built as separate oneTBB tasks, and binning passes
// over more than parallelBinning references are split across threads too, and so are
// partitions of ranges that large.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "accel/wide_build.h"

namespace raycast {
namespace {

using Box = WideBox;
using PrimRef = WidePrimRef;

constexpr int binCount = 32;
constexpr int maxSahDepth = 40;                   // wide levels; deeper nodes split at the median so the traversal stack suffices
constexpr std::size_t parallelGrain = 8192;       // subtrees larger than this become separate tasks
constexpr std::size_t parallelBinning = 1 << 17;  // binning passes larger than this use several threads
constexpr std::size_t twoBinSets = 128;            // serial binning passes this large use two bin sets (see bin)

struct Range {
    std::size_t begin = 0, end = 0;
    Box bounds;     // of the primitives
    Box centroids;  // of their doubled centroids

    std::size_t count() const { return end - begin; }
};

struct Bins {
    Box box[3][binCount];
    std::uint32_t count[3][binCount] = {};

    void merge(const Bins& other) {
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < binCount; ++b) {
                box[a][b].grow(other.box[a][b]);
                count[a][b] += other.count[a][b];
            }
    }
};

// Maps doubled centroids to bin numbers on all three axes at once; the same arithmetic decides
// binning and partitioning, so they always agree.
struct BinMap {
    __m128 lo, scale;
    __m128i last;

    BinMap(const Box& centroids, int bins) : last(_mm_set1_epi32(bins - 1)) {
        lo = centroids.lo();
        const __m128 extent = _mm_sub_ps(centroids.hi, lo);
        // 0.99999 keeps the largest centroid inside the last bin; a flat axis maps to bin 0.
        const __m128 s = _mm_div_ps(_mm_set1_ps(static_cast<float>(bins) * 0.99999f), extent);
        scale = _mm_and_ps(s, _mm_cmpgt_ps(extent, _mm_setzero_ps()));
    }
    __m128i bins(__m128 c) const {
        const __m128i b = _mm_cvttps_epi32(_mm_mul_ps(_mm_sub_ps(c, lo), scale));
        return _mm_min_epi32(_mm_max_epi32(b, _mm_setzero_si128()), last);
    }
};

// Which side of a SAH split (axis, last bin of the left half) a reference falls on, as a mask in
// all four lanes: the compare of all three bins against the last left one, its `axis` lane
// broadcast. No scalar round trip, and the mask selects without branches (partitionSpan).
struct SplitTest {
    BinMap map;
    __m128i lastLeft, axisLane;

    SplitTest(const Box& centroids, int bins, int axis, int lastLeftBin)
        : map(centroids, bins), lastLeft(_mm_set1_epi32(lastLeftBin)), axisLane(_mm_set1_epi32(axis)) {}
    __m128 right(const PrimRef& p) const {
        return _mm_permutevar_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(map.bins(p.centroid2()), lastLeft)), axisLane);
    }
    bool isLeft(const PrimRef& p) const { return _mm_movemask_ps(right(p)) == 0; }
};

// Fewer bins for small ranges, whose SAH sweep (over every bin of three axes) otherwise costs
// more than binning their references. Embree uses 4 + n / 20 (heuristic_binning.h), which made
// more packs here; 8 + n / 8 gives trees of the same SAH cost for fewer build instructions than
// 32 bins (docs/meshes.md, "BVH").
int binsFor(std::size_t n) { return static_cast<int>(std::min<std::size_t>(binCount, 8 + n / 8)); }

class Builder {
public:
    Builder(std::size_t count, const WideLeafMaker& makeLeaf, PageArray<WideNode>& nodes)
        : nodes_(nodes), prims_(count), count_(count), makeLeaf_(makeLeaf), leafSize_(makeLeaf.size) {}

    std::uint32_t run(const WideRefSource& source) {
        const std::size_t n = count_;
        const auto gather = [&](const tbb::blocked_range<std::size_t>& r, Range acc) {
            source(r.begin(), r.end(), &prims_[r.begin()]);
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                acc.bounds.grow(prims_[i].negLo, prims_[i].hi);
                acc.centroids.growPoint(prims_[i].centroid2());
            }
            return acc;
        };
        // A tree of one chunk is gathered on this thread: the first parallel call starts oneTBB's
        // worker threads, which costs a scene of a few objects more than its whole build.
        constexpr std::size_t chunk = 4096;
        Range root = n <= chunk ? gather(tbb::blocked_range<std::size_t>(0, n, chunk), Range{})
                                : tbb::parallel_reduce(tbb::blocked_range<std::size_t>(0, n, chunk), Range{}, gather,
                                                       [](Range a, const Range& b) {
                                                           a.bounds.grow(b.bounds);
                                                           a.centroids.grow(b.centroids);
                                                           return a;
                                                       });
        root.begin = 0;
        root.end = n;
        return build(root, 0);
    }

    std::uint32_t nodeCount() const { return nextNode_.load(); }

private:
    std::uint32_t leafCost(std::size_t n) const { return static_cast<std::uint32_t>((n + leafSize_ - 1) / leafSize_); }

    std::uint32_t build(const Range& range, int depth) {
        if (range.count() <= leafSize_) return makeLeaf_.make(&prims_[range.begin], range.count());
        Range kids[wideBvhWidth];
        int n = 1;
        kids[0] = range;
        const bool median = depth >= maxSahDepth;
        while (n < wideBvhWidth) {
            // Split the child with the largest area (by count in median mode, to bound the depth).
            int best = -1;
            float bestKey = -1;
            for (int i = 0; i < n; ++i) {
                if (kids[i].count() <= leafSize_) continue;
                const float key = median ? static_cast<float>(kids[i].count()) : kids[i].bounds.halfArea();
                if (key > bestKey) { bestKey = key; best = i; }
            }
            if (best < 0) break;
            split(kids[best], median, kids[best], kids[n]);
            ++n;
        }
        const std::uint32_t index = nextNode_.fetch_add(1);
        WideNode& node = nodes_[index];
        for (int i = 0; i < wideBvhWidth; ++i) {
            alignas(16) float lo[4], hi[4];
            if (i < n) {
                _mm_store_ps(lo, kids[i].bounds.lo());
                _mm_store_ps(hi, kids[i].bounds.hi);
            } else {
                std::fill_n(lo, 4, INFINITY);
                std::fill_n(hi, 4, -INFINITY);
                node.child[i] = wideEmptyChild;
            }
            for (int a = 0; a < 3; ++a) {
                node.bounds[2 * a][i] = lo[a];
                node.bounds[2 * a + 1][i] = hi[a];
            }
        }
        if (range.count() > parallelGrain) {
            tbb::parallel_for(0, n, [&](int i) { node.child[i] = build(kids[i], depth + 1); });
        } else {
            for (int i = 0; i < n; ++i) node.child[i] = build(kids[i], depth + 1);
        }
        return index;
    }

    Bins bin(const Range& range, const BinMap& map) const {
        auto binOne = [&](const PrimRef& p, Bins& bins) {
            alignas(16) std::int32_t b[4];
            _mm_store_si128(reinterpret_cast<__m128i*>(b), map.bins(p.centroid2()));
            for (int a = 0; a < 3; ++a) {
                bins.box[a][b[a]].grow(p.negLo, p.hi);
                ++bins.count[a][b[a]];
            }
        };
        // Neighbouring references mostly fall in the same bin (the partitions sort them in
        // space), and each update then waits for the previous one's store: two bin sets, for
        // even and odd references, make two independent chains.
        auto binSome = [&](std::size_t begin, std::size_t end, Bins& bins) {
            if (end - begin < twoBinSets) {
                for (std::size_t k = begin; k < end; ++k) binOne(prims_[k], bins);
                return;
            }
            Bins odd;
            std::size_t k = begin;
            for (; k + 1 < end; k += 2) {
                binOne(prims_[k], bins);
                binOne(prims_[k + 1], odd);
            }
            if (k < end) binOne(prims_[k], bins);
            bins.merge(odd);
        };
        if (range.count() <= parallelBinning) {
            Bins bins;
            binSome(range.begin, range.end, bins);
            return bins;
        }
        return tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(range.begin, range.end, parallelBinning / 4), Bins{},
            [&](const tbb::blocked_range<std::size_t>& r, Bins bins) {
                binSome(r.begin(), r.end(), bins);
                return bins;
            },
            [](Bins a, const Bins& b) {
                a.merge(b);
                return a;
            });
    }

    // Splits `range` into two non-empty halves (`left` may alias `range`).
    void split(Range range, bool median, Range& left, Range& right) {
        SahSplit sah;
        if (!median) sah = findSahSplit(range);
        if (sah.axis >= 0 && partition(range, sah, left, right)) return;
        medianSplit(range, left, right);
    }

    // The SAH's best split: axis (-1 when every centroid coincides), last bin of the left half,
    // and both halves' bounds. The bins along the split axis hold each reference exactly once,
    // and the partition puts it on the side of its bin (the same BinMap arithmetic), so the
    // halves' bounds are unions of bin boxes: the partition need not grow them per reference.
    struct SahSplit {
        int bins = binCount, axis = -1, lastLeftBin = 0;
        Box left, right;
    };
    SahSplit findSahSplit(const Range& range) const {
        SahSplit best;
        const int used = binsFor(range.count());
        const BinMap map(range.centroids, used);
        const Bins bins = bin(range, map);
        float bestCost = std::numeric_limits<float>::infinity();
        alignas(16) float extent[4];
        _mm_store_ps(extent, _mm_add_ps(range.centroids.hi, range.centroids.negLo));
        for (int a = 0; a < 3; ++a) {
            if (!(extent[a] > 0)) continue;
            float rightArea[binCount];
            std::uint32_t rightCount[binCount];
            Box acc;
            std::uint32_t count = 0;
            for (int b = used - 1; b > 0; --b) {
                acc.grow(bins.box[a][b]);
                count += bins.count[a][b];
                rightArea[b] = acc.halfArea();
                rightCount[b] = count;
            }
            acc = Box{};
            count = 0;
            for (int b = 0; b < used - 1; ++b) {
                acc.grow(bins.box[a][b]);
                count += bins.count[a][b];
                if (count == 0 || rightCount[b + 1] == 0) continue;
                const float cost = acc.halfArea() * leafCost(count) + rightArea[b + 1] * leafCost(rightCount[b + 1]);
                if (cost < bestCost) {
                    bestCost = cost;
                    best.axis = a;
                    best.lastLeftBin = b;
                }
            }
        }
        if (best.axis < 0) return best;
        best.bins = used;
        for (int b = 0; b < used; ++b) (b <= best.lastLeftBin ? best.left : best.right).grow(bins.box[best.axis][b]);
        return best;
    }

    // In-place partition by the SAH's split that also gathers both halves' centroid bounds;
    // false when one half is empty. Ranges larger than parallelBinning are partitioned in
    // parallel: otherwise the first splits of a large mesh, over millions of references each,
    // run on one thread.
    bool partition(const Range& range, const SahSplit& sah, Range& left, Range& right) {
        const SplitTest test(range.centroids, sah.bins, sah.axis, sah.lastLeftBin);
        Range l, r;
        const std::size_t mid = range.count() > parallelBinning ? partitionParallel(range.begin, range.end, test, l, r)
                                                                : partitionSpan(range.begin, range.end, test, l, r);
        if (mid == range.begin || mid == range.end) return false;
        l.bounds = sah.left;
        r.bounds = sah.right;
        l.begin = range.begin;
        l.end = r.begin = mid;
        r.end = range.end;
        left = l;
        right = r;
        return true;
    }

    // Partitions [begin, end) in place, growing l's and r's centroid bounds by the two halves
    // (their bounds come from the bins: SahSplit); returns where the right half starts. Block
    // partitioning (Edelkamp and Weiss, "BlockQuicksort", 2016): a block of references at each
    // end is classified without branches, the offsets of those on the wrong side noted, and the
    // noted pairs swapped. The classic loop's exits hang on each reference's side, close to
    // random between neighbours (the gain on the bench's largest mesh: docs/meshes.md, "BVH").
    // Each reference grows its side's centroid box when classified (selected by mask); what is
    // left in the middle, under two blocks, goes through the classic loop, which grows some boxes
    // by references already counted: harmless, growing is a maximum.
    std::size_t partitionSpan(std::size_t begin, std::size_t end, const SplitTest& test, Range& l, Range& r) {
        constexpr int block = 64;
        std::size_t i = begin, j = end;
        if (j - i >= 2 * block) {
            const __m128 none = _mm_set1_ps(-INFINITY);
            Box lc, rc;  // doubled centroids of both sides
            auto classify = [&](const PrimRef& p) {
                const __m128 right = test.right(p);
                const __m128 c = p.centroid2(), negC = _mm_sub_ps(_mm_setzero_ps(), c);
                lc.grow(_mm_blendv_ps(negC, none, right), _mm_blendv_ps(c, none, right));
                rc.grow(_mm_blendv_ps(none, negC, right), _mm_blendv_ps(none, c, right));
                return _mm_movemask_ps(right) & 1;
            };
            std::uint8_t wrongLeft[block], wrongRight[block];  // offsets in the blocks [i, i + block) and (j - block, j]
            int nl = 0, nr = 0, sl = 0, sr = 0;
            while (j - i >= 2 * block) {
                if (nl == 0) {
                    sl = 0;
                    for (int k = 0; k < block; ++k) {
                        wrongLeft[nl] = static_cast<std::uint8_t>(k);
                        nl += classify(prims_[i + k]);
                    }
                }
                if (nr == 0) {
                    sr = 0;
                    for (int k = 0; k < block; ++k) {
                        wrongRight[nr] = static_cast<std::uint8_t>(k);
                        nr += 1 - classify(prims_[j - 1 - k]);
                    }
                }
                const int n = std::min(nl, nr);
                for (int m = 0; m < n; ++m) std::swap(prims_[i + wrongLeft[sl + m]], prims_[j - 1 - wrongRight[sr + m]]);
                nl -= n;
                nr -= n;
                sl += n;
                sr += n;
                if (nl == 0) i += block;
                if (nr == 0) j -= block;
            }
            l.centroids.grow(lc);
            r.centroids.grow(rc);
        }
        auto addLeft = [&](const PrimRef& p) { l.centroids.growPoint(p.centroid2()); };
        auto addRight = [&](const PrimRef& p) { r.centroids.growPoint(p.centroid2()); };
        while (true) {
            while (i < j && test.isLeft(prims_[i])) addLeft(prims_[i++]);
            while (i < j && !test.isLeft(prims_[j - 1])) addRight(prims_[--j]);
            if (i >= j) break;
            std::swap(prims_[i], prims_[j - 1]);
            addLeft(prims_[i++]);
            addRight(prims_[--j]);
        }
        return i;
    }

    // A fixed number of chunks (so that the tree does not depend on the thread count), each
    // partitioned in place in parallel; then the right elements left of the final split point
    // are swapped, in parallel, with the left elements right of it (equally many).
    std::size_t partitionParallel(std::size_t begin, std::size_t end, const SplitTest& test, Range& l, Range& r) {
        constexpr int chunks = 16;
        std::size_t first[chunks + 1], mid[chunks];
        Range lc[chunks], rc[chunks];
        for (int c = 0; c <= chunks; ++c) first[c] = begin + (end - begin) * c / chunks;
        tbb::parallel_for(0, chunks, [&](int c) { mid[c] = partitionSpan(first[c], first[c + 1], test, lc[c], rc[c]); });
        std::size_t split = begin;
        for (int c = 0; c < chunks; ++c) {
            split += mid[c] - first[c];
            l.centroids.grow(lc[c].centroids);
            r.centroids.grow(rc[c].centroids);
        }
        // Misplaced runs: right elements in [begin, split), left elements in [split, end).
        struct Run { std::size_t at, count; };
        Run wrongRight[chunks], wrongLeft[chunks];
        int nr = 0, nl = 0;
        for (int c = 0; c < chunks; ++c) {
            const std::size_t a = std::max(mid[c], begin), b = std::min(first[c + 1], split);
            if (a < b) wrongRight[nr++] = {a, b - a};
            const std::size_t e = std::max(first[c], split), f = std::min(mid[c], end);
            if (e < f) wrongLeft[nl++] = {e, f - e};
        }
        // Pair them up into swaps of equal length (at most nr + nl of them).
        struct Swap { std::size_t a, b, count; };
        Swap swaps[2 * chunks];
        int ns = 0;
        for (int i = 0, j = 0; i < nr && j < nl;) {
            const std::size_t n = std::min(wrongRight[i].count, wrongLeft[j].count);
            swaps[ns++] = {wrongRight[i].at, wrongLeft[j].at, n};
            wrongRight[i].at += n;
            wrongLeft[j].at += n;
            if ((wrongRight[i].count -= n) == 0) ++i;
            if ((wrongLeft[j].count -= n) == 0) ++j;
        }
        tbb::parallel_for(0, ns, [&](int k) {
            std::swap_ranges(&prims_[swaps[k].a], &prims_[swaps[k].a] + swaps[k].count, &prims_[swaps[k].b]);
        });
        return split;
    }

    // Object median along the widest centroid axis (and by position in the range when all
    // centroids coincide).
    void medianSplit(Range range, Range& left, Range& right) {
        alignas(16) float extent[4];
        _mm_store_ps(extent, _mm_add_ps(range.centroids.hi, range.centroids.negLo));
        const int axis = extent[0] >= extent[1] && extent[0] >= extent[2] ? 0 : (extent[1] >= extent[2] ? 1 : 2);
        const std::size_t mid = range.begin + range.count() / 2;
        auto key = [axis](const PrimRef& p) {
            alignas(16) float c[4];
            _mm_store_ps(c, p.centroid2());
            return c[axis];
        };
        std::nth_element(&prims_[range.begin], &prims_[mid], &prims_[0] + range.end,
                         [&](const PrimRef& a, const PrimRef& b) { return key(a) < key(b); });
        Range l, r;
        for (std::size_t k = range.begin; k < mid; ++k) {
            l.bounds.grow(prims_[k].negLo, prims_[k].hi);
            l.centroids.growPoint(prims_[k].centroid2());
        }
        for (std::size_t k = mid; k < range.end; ++k) {
            r.bounds.grow(prims_[k].negLo, prims_[k].hi);
            r.centroids.growPoint(prims_[k].centroid2());
        }
        l.begin = range.begin;
        l.end = r.begin = mid;
        r.end = range.end;
        left = l;
        right = r;
    }

    PageArray<WideNode>& nodes_;
    PageArray<PrimRef> prims_;
    const std::size_t count_;
    const WideLeafMaker& makeLeaf_;
    const std::size_t leafSize_;
    std::atomic<std::uint32_t> nextNode_{0};
};

}  // namespace

std::uint32_t buildWideBvh(std::size_t count, const WideRefSource& refs, const WideLeafMaker& makeLeaf,
                           PageArray<WideNode>& nodes) {
    // Every inner node has at least two children and every leaf at least one primitive.
    nodes = PageArray<WideNode>(count);
    std::uint32_t used = 0, root = wideEmptyChild;
    if (count > 0) {
        Builder builder(count, makeLeaf, nodes);
        root = builder.run(refs);
        used = builder.nodeCount();
    }
    nodes.trim(used);
    return root;
}

}  // namespace raycast
