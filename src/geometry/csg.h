// Constructive solid geometry (the `Union`, `Intersection` and `Difference` blocks): a tree of
// operations over solid operands, nested to any depth, as plain data. The operands are surfaces of
// the other kinds, kept in the scene's arrays like any surface but no objects of their own; the
// acceleration layer answers a CSG's ray queries through them (accel/csg_accel.h).
//
// A point is inside a union when it is inside any operand, inside an intersection when it is
// inside all, inside a difference when it is inside the first and none of the others. The
// surface is where that changes along a ray: a hit of an operand counts when the other operands
// on its way to the root leave it on the boundary of the whole (Roth 1982, "Ray Casting for
// Modeling Solids"; the point classification of POV-Ray's CSG).
//
// What a kind must answer to be an operand (a solid): `double solidDistance(const Kind&, p)`,
// negative inside and positive outside, of the size of the distance to the surface near it (so
// that one tolerance in length classifies points on the surface), or, for a kind whose function
// is evaluated by its inner structure, `solidByField<Kind>` (the blob: accel/shape_queries.h,
// solidDistanceOf); and its normals must point outward. A kind whose surfaces may or may not enclose a solid (an uncapped cylinder) says why
// not with `const char* notSolid(const Kind&)` (null: a solid).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/aabb.h"
#include "core/transform.h"
#include "geometry/blob.h"
#include "geometry/shape.h"

namespace raycast {

struct ShapeRef;

struct CsgNode {
    enum class Op : std::uint8_t { Operand, Union, Intersection, Difference };
    static constexpr std::uint32_t none = ~0u;

    Op            op = Op::Operand;
    std::uint32_t parent = none;   // the node this one is an operand of (none: the root)
    std::uint32_t position = 0;    // which operand of its parent it is (0: the first)
    std::uint32_t first = 0, count = 0;  // operations: their operands, Csg::operands[first, first + count)
    Aabb          box;             // what the node can reach, in the CSG's coordinates
    // Operands only:
    std::uint32_t shape = none;      // index into Csg::shapes
    std::uint32_t transform = none;  // index into Csg::transforms (none: placed as given)
    std::uint32_t material = 0;      // index into Scene::materials
    double        tolerance = 0;     // points within this of its surface (its own length unit)
                                     // count as on it: inside a closed solid, outside an open one
    bool          flipped = false;   // subtracted an odd number of times: its normal turns inward
};

struct Csg {
    // The block names of the kind (geometry/registry.h, blockNames); the root's operation.
    static constexpr std::array<std::string_view, 3> blockNames{"Union", "Intersection", "Difference"};

    std::vector<CsgNode>   nodes;      // [0] is the root
    std::vector<std::uint32_t> operands;  // the operations' operand lists (node indices)
    std::vector<ShapeRef>  shapes;     // of the operands that are surfaces, in the scene's arrays
    std::vector<std::uint32_t> leaves; // the nodes that are surfaces, in file order
    std::vector<Transform> transforms; // operand space to the CSG's, where not the identity
};

template <class Shape>
inline constexpr bool solidByField = false;
template <>
inline constexpr bool solidByField<Blob> = true;  // inside where its sum exceeds T

// Whether a kind's surfaces enclose solids (some of them may still not: notSolid).
template <class Shape>
constexpr bool isSolidKind = solidByField<Shape> || requires(const Shape& s, const Vec3& p) { solidDistance(s, p); };

// A CSG's operands are reached through the acceleration layer (accel/csg_accel.h).
template <>
inline constexpr bool hasInnerStructure<Csg> = true;

// The scene builder's hook for the operands' own materials (scene/shape_block.h, PartMaterial):
// `part` is the operand's node.
inline void setPartMaterial(Csg& csg, std::uint32_t part, std::uint32_t material) { csg.nodes[part].material = material; }

// The root's box: an intersection reaches no further than its smallest operand (the overlap of
// their boxes), a difference no further than its first.
inline Aabb bounds(const Csg& csg) { return csg.nodes[0].box; }

// Relative tolerance of the point classification: hit points of the analytic kinds are exact
// to rounding (1e-15 of their distance), the root finders' to 1e-9 of their box, far inside it;
// a gap between surfaces narrower than 1e-7 of an operand's size is none.
inline constexpr double csgTolerance = 1e-7;

}  // namespace raycast
