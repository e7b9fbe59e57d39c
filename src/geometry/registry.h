// The one list of surface kinds. Everything that depends on the set of kinds is derived from
// RAYCAST_SHAPES below, as pbrt-v4 derives its shapes' dispatch from one type list
// (TaggedPointer<Sphere, Cylinder, ...>): the ShapeKind enum, the per-kind arrays of a scene
// (ShapeArrays, which Scene holds), the dispatch of every per-kind call (visitShape), and the
// scene builder's table of object blocks (scene/build.cpp, which looks for the reader
// `read<Kind>Block` of each kind, scene/shape_block.h). So a new surface kind is its own files
// (its type and functions here in geometry/, its block reader in scene/) plus its line in the
// list and its header's #include. docs/architecture.md walks through adding one.
//
// What a kind's type must answer is said in geometry/shape.h.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <vector>

#include "geometry/blob.h"
#include "geometry/box.h"
#include "geometry/cone.h"
#include "geometry/csg.h"
#include "geometry/cylinder.h"
#include "geometry/disc.h"
#include "geometry/implicit.h"
#include "geometry/mesh.h"
#include "geometry/plane.h"
#include "geometry/quadric.h"
#include "geometry/sphere.h"
#include "geometry/torus.h"
#include "geometry/triangle.h"

// X(Kind, Type, array, gpu): the kind, which names its ShapeKind value and its scene file block;
// the geometry type of one such surface; the member of ShapeArrays that holds them; whether the
// GPU renderer's shaders draw it (src/gpu/shaders/: a kind without its shader is refused there by
// name, so a new kind starts as `false`). The order is that of the object blocks in the scene
// builder's messages ("known types: ...").
#define RAYCAST_SHAPES(X)                       \
    X(Plane,    Plane,        planes,    true)  \
    X(Sphere,   Sphere,       spheres,   true)  \
    X(Cylinder, Cylinder,     cylinders, true)  \
    X(Triangle, Triangle,     triangles, true)  \
    X(Quadric,  Quadric,      quadrics,  true)  \
    X(Mesh,     MeshInstance, meshes,    true)  \
    X(Blob,     Blob,         blobs,     true)  \
    X(Implicit, Implicit,     implicits, true)  \
    X(Box,      Box,          boxes,     true)  \
    X(Torus,    Torus,        tori,      true)  \
    X(Cone,     Cone,         cones,     true)  \
    X(Disc,     Disc,         discs,     true)  \
    X(Csg,      Csg,          csgs,      true)

namespace raycast {

enum class ShapeKind : std::uint8_t {
#define RAYCAST_KIND_ENUM(Kind, Type, array, gpu) Kind,
    RAYCAST_SHAPES(RAYCAST_KIND_ENUM)
#undef RAYCAST_KIND_ENUM
};

// The handle that names one surface of a scene: its kind and its index in that kind's array.
struct ShapeRef {
    ShapeKind kind;
    std::uint32_t index;  // into the scene's array of that kind
};

// Facts about each kind's type: ShapeTraits<Sphere>::kind is ShapeKind::Sphere, ::name "Sphere".
template <class Shape>
struct ShapeTraits;
#define RAYCAST_KIND_TRAITS(Kind, Type, array, gpu)  \
    template <>                                               \
    struct ShapeTraits<Type> {                                \
        static constexpr ShapeKind kind = ShapeKind::Kind;    \
        static constexpr std::string_view name = #Kind;       \
        static constexpr bool drawnOnGpu = gpu;               \
    };
RAYCAST_SHAPES(RAYCAST_KIND_TRAITS)
#undef RAYCAST_KIND_TRAITS

// The scene file's block names of a kind: its name, unless its type lists its own (CSG's three
// operations are one kind).
template <class Shape>
constexpr auto blockNames() {
    if constexpr (requires { Shape::blockNames; })
        return Shape::blockNames;
    else
        return std::array<std::string_view, 1>{ShapeTraits<Shape>::name};
}

// One member per kind, named as the list names it, each a Slot<Type> (a scene's std::vector of
// each kind; the acceleration layer's per-kind structures). of<Type>() is the member by type.
template <template <class> class Slot>
struct PerKind {
#define RAYCAST_KIND_MEMBER(Kind, Type, array, gpu) Slot<Type> array;
    RAYCAST_SHAPES(RAYCAST_KIND_MEMBER)
#undef RAYCAST_KIND_MEMBER

    template <class Shape>
    constexpr auto& of() { return member<Shape>(*this); }
    template <class Shape>
    constexpr const auto& of() const { return member<Shape>(*this); }

private:
    template <class Shape, class Self>
    static constexpr auto& member(Self& self) {
#define RAYCAST_KIND_SELECT(Kind, Type, array, gpu) if constexpr (std::is_same_v<Shape, Type>) return self.array; else
        RAYCAST_SHAPES(RAYCAST_KIND_SELECT)
#undef RAYCAST_KIND_SELECT
        static_assert(std::is_same_v<Shape, void>, "not a kind of RAYCAST_SHAPES");
    }
};

template <class Shape>
using ShapeVector = std::vector<Shape>;
// The surfaces of a scene, one flat array per kind (ShapeKind::Sphere indexes `spheres`).
using ShapeArrays = PerKind<ShapeVector>;

// f(shape) for the surface `ref` names: one switch, no virtual call. Every branch must return
// the same type. Always inlined, as the hand-written switches it replaces were: a call would
// stand between every ray query and its kind's code.
template <class F>
[[gnu::always_inline]] inline decltype(auto) visitShape(const ShapeArrays& shapes, ShapeRef ref, F&& f) {
    switch (ref.kind) {
#define RAYCAST_KIND_CASE(Kind, Type, array, gpu) \
    case ShapeKind::Kind: return f(shapes.array[ref.index]);
        RAYCAST_SHAPES(RAYCAST_KIND_CASE)
#undef RAYCAST_KIND_CASE
    }
    __builtin_unreachable();  // every enumerator has its case
}

// f(std::type_identity<Type>{}) for each kind's type, in the list's order.
template <class F>
void forEachShapeType(F&& f) {
#define RAYCAST_KIND_CALL(Kind, Type, array, gpu) f(std::type_identity<Type>{});
    RAYCAST_SHAPES(RAYCAST_KIND_CALL)
#undef RAYCAST_KIND_CALL
}

}  // namespace raycast
