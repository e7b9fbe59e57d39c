// Entry-point search in the triangle BVH for a bundle of rays (accel/frustum.h; Reshetov,
// Soupikov and Hurley 2005): walk down from the root while at most one child may meet the
// frustum. A tile's primary rays then start below the levels every one of them would test, or
// are not traced at all. In a 8-wide tree a tile of 16 x 16 pixels mostly sees one child of
// the top one or two levels.
#include <algorithm>
#include <cmath>

#include "accel/triangle_bvh.h"

namespace raycast {
namespace {

// The frustum is exact (double) but the traversal tests float rays: the origin and direction
// rounded to float, off the frustum's rays by up to 2^-24 of the eye's and the box's largest
// coordinate. Boxes are grown by 2^-20 of that before the test, sixteen times the rounding.
constexpr double floatSlack = 0x1.0p-20;

bool mayOverlap(const Frustum& frustum, const WideNode& node, int slot, double eyeMagnitude) {
    double magnitude = eyeMagnitude;
    for (int row = 0; row < 6; ++row) magnitude = std::max(magnitude, std::fabs(static_cast<double>(node.bounds[row][slot])));
    const double slack = floatSlack * magnitude;
    float lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
        lo[a] = static_cast<float>(node.bounds[2 * a][slot] - slack);  // rounding moves it by far less than slack
        hi[a] = static_cast<float>(node.bounds[2 * a + 1][slot] + slack);
    }
    return frustum.mayOverlap(lo, hi);
}

}  // namespace

std::uint32_t TriangleBvh::entryFor(const Frustum& frustum) const {
    if (root_ == emptyChild) return emptyChild;
    const double eyeMagnitude = maxComponent(abs(frustum.eye()));
    std::uint32_t ref = root_;
    while (!(ref & leafBit)) {
        const WideNode& node = nodes_[ref];
        std::uint32_t only = emptyChild;
        int seen = 0;
        for (int slot = 0; slot < width && seen < 2; ++slot) {
            if (node.child[slot] == emptyChild || !mayOverlap(frustum, node, slot, eyeMagnitude)) continue;
            only = node.child[slot];
            ++seen;
        }
        if (seen == 0) return emptyChild;
        if (seen == 2) break;
        ref = only;
    }
    return ref;
}

}  // namespace raycast
