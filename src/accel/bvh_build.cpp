// Binned SAH construction (Wald 2007): at each node the primitives' centroids are sorted into
// 16 bins per axis, and the plane between bins with the lowest surface-area cost is chosen.
// Large subtrees are built in parallel (oneTBB); nodes come from one pre-sized array with an
// atomic cursor, so the result does not depend on the thread count except for node order.
#include <algorithm>
#include <atomic>
#include <cmath>

#include <tbb/parallel_invoke.h>

#include "accel/bvh.h"
#include "core/float_round.h"

namespace raycast {
namespace {

constexpr int binCount = 16;
constexpr int maxSahDepth = 48;          // deeper nodes split at the median so the traversal stack (64) suffices
constexpr std::size_t parallelGrain = 4096;  // subtrees larger than this are built as separate tasks

struct Builder {
    std::span<const Aabb> boxes;
    std::vector<Vec3> centres;
    std::vector<std::uint32_t>& prims;
    std::vector<BvhNode>& nodes;
    std::atomic<std::uint32_t> nextNode{1};

    void setBounds(BvhNode& node, const Aabb& b) {
        for (int a = 0; a < 3; ++a) {
            node.lo[a] = outwardLower(b.lo[a]);
            node.hi[a] = outwardUpper(b.hi[a]);
        }
    }

    void makeLeaf(BvhNode& node, std::size_t begin, std::size_t end) {
        node.offset = static_cast<std::uint32_t>(begin);
        node.count = static_cast<std::uint32_t>(end - begin);
    }

    // Splits [begin, end) into two non-empty halves and returns the middle, or begin for a leaf.
    std::size_t split(std::size_t begin, std::size_t end, const Aabb& bounds, int depth) {
        const std::size_t n = end - begin;
        if (n <= 1) return begin;
        Aabb centroidBounds;
        for (std::size_t k = begin; k < end; ++k) centroidBounds.grow(centres[prims[k]]);
        const Vec3 extent = centroidBounds.extent();
        int axis = 0;
        if (extent.y > extent[axis]) axis = 1;
        if (extent.z > extent[axis]) axis = 2;
        if (!(extent[axis] > 0)) {  // all centroids coincide: SAH cannot separate them
            return n <= static_cast<std::size_t>(Bvh::maxLeafSize) ? begin : begin + n / 2;
        }
        if (depth >= maxSahDepth) return medianSplit(begin, end, axis);

        double bestCost = INFINITY;
        int bestAxis = -1, bestBin = -1;
        for (int a = 0; a < 3; ++a) {
            if (!(extent[a] > 0)) continue;
            Aabb binBox[binCount];
            std::size_t binN[binCount] = {};
            const double scale = binCount / extent[a];
            for (std::size_t k = begin; k < end; ++k) {
                const std::uint32_t p = prims[k];
                int b = static_cast<int>((centres[p][a] - centroidBounds.lo[a]) * scale);
                b = std::clamp(b, 0, binCount - 1);
                binBox[b].grow(boxes[p]);
                ++binN[b];
            }
            // Sweep from the right to get the cost of every right half, then from the left.
            double rightArea[binCount];
            std::size_t rightN[binCount];
            Aabb acc;
            std::size_t count = 0;
            for (int b = binCount - 1; b > 0; --b) {
                acc.grow(binBox[b]);
                count += binN[b];
                rightArea[b] = acc.surfaceArea();
                rightN[b] = count;
            }
            acc = Aabb{};
            count = 0;
            for (int b = 0; b < binCount - 1; ++b) {
                acc.grow(binBox[b]);
                count += binN[b];
                if (count == 0 || rightN[b + 1] == 0) continue;
                const double cost = acc.surfaceArea() * count + rightArea[b + 1] * rightN[b + 1];
                if (cost < bestCost) { bestCost = cost; bestAxis = a; bestBin = b; }
            }
        }
        // Cost in units of one primitive test, with a node visit costing about one test.
        const double area = bounds.surfaceArea();
        const double splitCost = area > 0 ? 1.0 + bestCost / area : INFINITY;
        if (n <= static_cast<std::size_t>(Bvh::maxLeafSize) && splitCost >= static_cast<double>(n)) return begin;
        if (bestAxis < 0) return medianSplit(begin, end, axis);

        const double scale = binCount / extent[bestAxis];
        const double lo = centroidBounds.lo[bestAxis];
        auto mid = std::partition(prims.begin() + begin, prims.begin() + end, [&](std::uint32_t p) {
            int b = static_cast<int>((centres[p][bestAxis] - lo) * scale);
            return std::clamp(b, 0, binCount - 1) <= bestBin;
        });
        const std::size_t m = static_cast<std::size_t>(mid - prims.begin());
        if (m == begin || m == end) return medianSplit(begin, end, axis);
        return m;
    }

    std::size_t medianSplit(std::size_t begin, std::size_t end, int axis) {
        const std::size_t m = begin + (end - begin) / 2;
        std::nth_element(prims.begin() + begin, prims.begin() + m, prims.begin() + end,
                         [&](std::uint32_t a, std::uint32_t b) { return centres[a][axis] < centres[b][axis]; });
        return m;
    }

    void build(std::uint32_t nodeIndex, std::size_t begin, std::size_t end, int depth) {
        Aabb bounds;
        for (std::size_t k = begin; k < end; ++k) bounds.grow(boxes[prims[k]]);
        BvhNode& node = nodes[nodeIndex];
        setBounds(node, bounds);
        const std::size_t mid = split(begin, end, bounds, depth);
        if (mid == begin) {
            makeLeaf(node, begin, end);
            return;
        }
        const std::uint32_t left = nextNode.fetch_add(2);
        node.offset = left;
        node.count = 0;
        if (end - begin > parallelGrain) {
            tbb::parallel_invoke([&] { build(left, begin, mid, depth + 1); },
                                 [&] { build(left + 1, mid, end, depth + 1); });
        } else {
            build(left, begin, mid, depth + 1);
            build(left + 1, mid, end, depth + 1);
        }
    }
};

}  // namespace

BoxRay::BoxRay(const Ray& ray) {
    for (int a = 0; a < 3; ++a) {
        origin[a] = static_cast<float>(ray.origin[a]);
        // A zero (or subnormal) component becomes a huge finite reciprocal, so (bound - origin) * invDir never
        // produces the NaN of 0 * infinity.
        const float d = static_cast<float>(ray.dir[a]);
        invDir[a] = 1.0f / (std::fabs(d) > 1e-30f ? d : std::copysign(1e-30f, d));
    }
}

Bvh::Bvh(std::span<const Aabb> boxes) {
    for (std::uint32_t i = 0; i < boxes.size(); ++i)
        if (!boxes[i].empty()) primitives_.push_back(i);
    if (primitives_.empty()) return;
    nodes_.resize(2 * primitives_.size());
    Builder builder{boxes, {}, primitives_, nodes_};
    builder.centres.resize(boxes.size());
    for (std::uint32_t i : primitives_) builder.centres[i] = boxes[i].centre();
    builder.build(0, 0, primitives_.size(), 0);
    nodes_.resize(builder.nextNode.load());
    nodes_.shrink_to_fit();
}

}  // namespace raycast
