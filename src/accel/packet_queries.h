// The per-kind calls of SceneAccel's packet queries (accel/scene_accel_packet.cpp), for up to
// eight rays at once: a kind whose inner structure answers packets (a mesh's triangle BVH) is
// asked once for them all, a plane by its SIMD test of the same rounding (accel/plane_packet.h),
// any other ray by ray through the single-ray calls (accel/shape_queries.h), so that each ray's
// answer is the single-ray query's.
#pragma once

#include <cstdint>
#include <type_traits>

#include "accel/plane_packet.h"
#include "accel/shape_queries.h"
#include "accel/wide_packet_traverse.h"

namespace raycast::packet_queries {

using wide_packet::lanes;

// Kinds whose rays may share a traversal: the packet visits objects in its own order, so a ray
// may test an object with a larger bound than alone, and its hit must not depend on that
// bound (beyond being within it). Not so for root searches over the ray's interval (the kinds
// with a spawn offset of their own: blobs, implicits), nor for kinds whose queries leave state in
// the thread's scratch for the shading of the hit (blobs, CSG), which a packet's rays would
// overwrite for each other.
template <class Shape>
constexpr bool packetExact = !hasScratch<Shape> && !asksOtherKinds<Shape> &&
                             !requires(const Shape& shape) { spawnOffset(shape); };

// Whether the shape's rays may still go in packets where a packet asks the objects in each ray's
// own single-ray order and with its own bounds (SceneAccel::intersect8 and occluded8 for the
// unbounded objects, a lone bounded object and a one-leaf tree's objects in the leaf's order):
// there each lane gets the single ray's query on the single ray's bound, whatever the kind, and
// only a hit's state for the shading must not be shared between lanes. A CSG's is its own
// (SurfaceHit::leaf, the operand hit; its scratch holds only the buffer of its operands in
// flight, cleared by each query), unless an operand is of a kind that leaves state in the
// scratch for the shading of its hit (a blob's terms, which the next lane's query overwrites
// before shadePacket shades the first lane). tests/csg_packet_test.cpp compares the two paths.
template <class Shape>
bool exactInOrder(const Scene& scene, const Shape& shape) {
    if constexpr (std::is_same_v<Shape, Csg>) {
        for (const ShapeRef& ref : shape.shapes)
            if (visitShape(scene, ref, [](const auto& operand) { return hasScratch<std::remove_cvref_t<decltype(operand)>>; }))
                return false;
        return true;
    } else {
        return packetExact<Shape>;
    }
}

// The shape's nearest hits for the rays set in `in` (rays[i] within (tMin, tMax[i]), in the
// shape's coordinates) into hits[i]: the rays that found one.
template <class Shape>
unsigned intersectShape(const InnerStructures& inner, const Shape& shape, std::uint32_t index, const Ray* rays,
                        unsigned in, double tMin, const double (&tMax)[lanes], SurfaceHit (&hits)[lanes],
                        const TileEntry& entry, TraversalScratch& scratch) {
    if constexpr (requires { inner.of<Shape>().intersect8(shape, index, rays, in, tMin, tMax, hits, entry); }) {
        return inner.of<Shape>().intersect8(shape, index, rays, in, tMin, tMax, hits, entry);
    } else if constexpr (std::is_same_v<Shape, Plane>) {
        double t[lanes];
        const unsigned found = plane_packet::crossings(shape, rays, in, tMin, tMax, t);
        for (unsigned a = found; a; a &= a - 1) {  // what intersect(Plane) sets
            const int i = __builtin_ctz(a);
            hits[i].t = t[i];
            hits[i].part = 0;
        }
        return found;
    } else {
        unsigned found = 0;
        for (unsigned a = in; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            if (shape_queries::intersectShape(inner, shape, index, rays[i], tMin, tMax[i], hits[i], entry, scratch))
                found |= 1u << i;
        }
        return found;
    }
}

// The rays set in `in` that the shape blocks within (tMin, tMax[i]).
template <class Shape>
unsigned occludedShape(const InnerStructures& inner, const Shape& shape, std::uint32_t index, const Ray* rays,
                       unsigned in, double tMin, const double (&tMax)[lanes], TraversalScratch& scratch) {
    if constexpr (requires { inner.of<Shape>().occluded8(shape, index, rays, in, tMin, tMax); }) {
        return inner.of<Shape>().occluded8(shape, index, rays, in, tMin, tMax);
    } else if constexpr (std::is_same_v<Shape, Plane>) {
        double t[lanes];
        return plane_packet::crossings(shape, rays, in, tMin, tMax, t);
    } else {
        unsigned blocked = 0;
        for (unsigned a = in; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            if (shape_queries::occludedShape(inner, shape, index, rays[i], tMin, tMax[i], scratch)) blocked |= 1u << i;
        }
        return blocked;
    }
}

}  // namespace raycast::packet_queries
