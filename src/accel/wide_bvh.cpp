// Collapsing the binary Bvh into eight-wide nodes (see wide_bvh.h).
#include "accel/wide_bvh.h"

#include <algorithm>

namespace raycast {
namespace {

float halfArea(const BvhNode& n) {
    const float x = n.hi[0] - n.lo[0], y = n.hi[1] - n.lo[1], z = n.hi[2] - n.lo[2];
    return x * y + y * z + z * x;
}

struct Collapser {
    const std::vector<BvhNode>& binary;
    std::span<const std::uint32_t> primitives;
    std::vector<WideNode>& nodes;
    std::vector<std::uint32_t>& slots;

    // The groups of binary leaf `b`, appended to slots; returns the leaf reference.
    std::uint32_t leaf(const BvhNode& b) {
        const auto first = static_cast<std::uint32_t>(slots.size() / WideBvh::groupSize);
        for (std::uint32_t k = b.offset; k < b.offset + b.count; k += WideBvh::groupSize)
            for (std::uint32_t lane = 0; lane < WideBvh::groupSize; ++lane)
                slots.push_back(k + lane < b.offset + b.count ? primitives[k + lane] : WideBvh::noItem);
        const auto count = static_cast<std::uint32_t>(slots.size() / WideBvh::groupSize) - first;
        return WideBvh::leafBit | (count - 1) << WideBvh::groupShift | first;
    }

    // The wide node for binary node `b` (a leaf becomes a node with one child); returns its index.
    std::uint32_t node(std::uint32_t b) {
        std::vector<std::uint32_t> open;
        if (binary[b].count > 0) {
            open.push_back(b);
        } else {
            open = {binary[b].offset, binary[b].offset + 1};
            while (open.size() < 8) {
                auto widest = open.end();
                for (auto it = open.begin(); it != open.end(); ++it)
                    if (binary[*it].count == 0 && (widest == open.end() || halfArea(binary[*it]) > halfArea(binary[*widest])))
                        widest = it;
                if (widest == open.end()) break;
                const std::uint32_t left = binary[*widest].offset;
                *widest = left;
                open.push_back(left + 1);
            }
        }
        const auto index = static_cast<std::uint32_t>(nodes.size());
        nodes.emplace_back();
        for (int row = 0; row < 6; ++row) std::fill_n(nodes[index].bounds[row], 8, row % 2 ? -INFINITY : INFINITY);
        std::fill_n(nodes[index].child, 8, 0u);
        for (std::size_t slot = 0; slot < open.size(); ++slot) {
            const BvhNode& c = binary[open[slot]];
            const std::uint32_t ref = c.count > 0 ? leaf(c) : node(open[slot]);
            WideNode& n = nodes[index];  // node() may have moved the vector
            for (int a = 0; a < 3; ++a) {
                n.bounds[2 * a][slot] = c.lo[a];
                n.bounds[2 * a + 1][slot] = c.hi[a];
            }
            n.child[slot] = ref;
        }
        return index;
    }
};

}  // namespace

WideBvh::WideBvh(const Bvh& binary) {
    if (binary.empty()) return;
    Collapser{binary.nodes(), binary.primitives(), nodes_, slots_}.node(0);
}

}  // namespace raycast
