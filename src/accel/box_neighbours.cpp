#include "accel/box_neighbours.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace raycast {

Aabb widenedBox(const Aabb& box) {
    const double largest = std::max(maxComponent(abs(box.lo)), maxComponent(abs(box.hi)));
    const double margin = 0x1p-16 * largest + 0x1p-60;
    const Vec3 m{margin, margin, margin};
    return {box.lo - m, box.hi + m};
}

std::vector<BoxNeighbours> boxNeighbours(std::span<const Aabb> boxes, std::span<const std::uint32_t> queried) {
    // Scanning stops after this many boxes: a query that would take longer gets `unknown`,
    // which only means that its rays take the BVH.
    constexpr std::size_t scanLimit = 256;
    const auto width = [&](std::uint32_t i) { return boxes[i].hi.x - boxes[i].lo.x; };
    // Boxes far wider along x than most (a rod across the scene) are checked by every query, so
    // that the sweep's window, as wide as the widest of the others, stays narrow.
    std::vector<std::uint32_t> order(boxes.size()), wide;
    std::iota(order.begin(), order.end(), 0u);
    std::vector<double> widths(boxes.size());
    for (std::uint32_t i = 0; i < boxes.size(); ++i) widths[i] = width(i);
    std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
    const double wideFrom = 8 * widths[widths.size() / 2];
    std::erase_if(order, [&](std::uint32_t i) {
        if (!(width(i) > wideFrom)) return false;
        wide.push_back(i);
        return true;
    });
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return boxes[a].lo.x < boxes[b].lo.x; });
    double widest = 0;
    for (std::uint32_t i : order) widest = std::max(widest, width(i));
    std::vector<BoxNeighbours> found(queried.size());
    for (std::size_t q = 0; q < queried.size(); ++q) {
        const Aabb& box = boxes[queried[q]];
        BoxNeighbours n;
        n.count = 0;
        std::size_t scanned = 0;
        // false when the answer is `unknown`.
        const auto consider = [&](std::uint32_t i) {
            if (++scanned > scanLimit) return false;
            if (i == queried[q] || !overlaps(boxes[i], box)) return true;
            if (n.count == BoxNeighbours::most) return false;
            n.index[n.count++] = i;
            return true;
        };
        bool known = true;
        for (std::uint32_t i : wide)
            if (!(known = consider(i))) break;
        // A box overlapping `box` along x begins at most `widest` before it and no later than its end.
        auto it = std::lower_bound(order.begin(), order.end(), box.lo.x - widest,
                                   [&](std::uint32_t i, double x) { return boxes[i].lo.x < x; });
        for (; known && it != order.end() && boxes[*it].lo.x <= box.hi.x; ++it) known = consider(*it);
        if (!known) n.count = BoxNeighbours::unknown;
        found[q] = n;
    }
    return found;
}

}  // namespace raycast
