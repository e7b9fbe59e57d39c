// The acceleration layer's part of the registry of kinds (geometry/registry.h): one member per
// kind, InnerAccel<Kind> for the kinds with an inner structure of their own, nothing for the
// others; and the per-thread scratch of ray queries, whose members are those structures'
// InnerAccel<Kind>::Scratch where they declare one. A kind with an inner structure adds its
// header here; no other kind appears in accel/.
#pragma once

#include <type_traits>

#include "accel/blob_accel.h"
#include "accel/csg_accel.h"
#include "accel/mesh_accel.h"
#include "geometry/registry.h"

namespace raycast {

template <class Shape>
struct NoInnerAccel {
    explicit NoInnerAccel(const Scene&) {}
};

template <class Shape>
using InnerSlot = std::conditional_t<hasInnerStructure<Shape>, InnerAccel<Shape>, NoInnerAccel<Shape>>;

struct InnerStructures : PerKind<InnerSlot> {
    explicit InnerStructures(const Scene& scene)
        : PerKind<InnerSlot>{
#define RAYCAST_INNER_BUILD(Kind, Type, array, gpu) InnerSlot<Type>(scene),
              RAYCAST_SHAPES(RAYCAST_INNER_BUILD)
#undef RAYCAST_INNER_BUILD
          } {}
};

// Kinds whose queries ask other kinds' (CSG's operands): they take all the structures and the
// thread's whole scratch.
template <class Shape>
constexpr bool asksOtherKinds = requires { InnerSlot<Shape>::asksOtherKinds; };

// Kinds whose inner structure keeps state between queries on one thread.
template <class Shape>
constexpr bool hasScratch = requires { typename InnerSlot<Shape>::Scratch; };

template <class Shape>
struct NoScratch {};

template <class Shape>
struct ScratchOf {
    using type = NoScratch<Shape>;
};
template <class Shape>
    requires hasScratch<Shape>
struct ScratchOf<Shape> {
    using type = typename InnerSlot<Shape>::Scratch;
};

template <class Shape>
using ScratchSlot = typename ScratchOf<Shape>::type;

// What ray queries keep between rays on one thread (the per-thread state lives here, in the
// traversal, not in globals): buffers a kind's inner structure reuses from ray to ray, and what
// the intersection that found a hit leaves for the shading of that hit (a blob's terms at the
// hit point). One per thread for the queries of one SceneAccel, which must outlive it; never
// shared between threads.
struct TraversalScratch : PerKind<ScratchSlot> {};

}  // namespace raycast
