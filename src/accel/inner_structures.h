// The acceleration layer's part of the registry of kinds (geometry/registry.h): one member per
// kind, InnerAccel<Kind> for the kinds with an inner structure of their own, nothing for the
// others. A kind with an inner structure adds its header here; no other kind appears in accel/.
#pragma once

#include <type_traits>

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
#define RAYCAST_INNER_BUILD(Kind, Type, array) InnerSlot<Type>(scene),
              RAYCAST_SHAPES(RAYCAST_INNER_BUILD)
#undef RAYCAST_INNER_BUILD
          } {}
};

}  // namespace raycast
