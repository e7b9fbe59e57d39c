#include "accel/inside_clear.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "accel/shape_queries.h"

namespace raycast {
namespace {

constexpr double startMargin = 0x1p-24, clearMargin = 0x1p-16;  // of the solid's size

template <class Shape>
constexpr bool convexSolid = std::is_same_v<Shape, Sphere> || std::is_same_v<Shape, Box> || std::is_same_v<Shape, Cylinder>;

const Transform& transformOf(const Scene& scene, const Object& object) {
    return object.transform == Object::untransformed ? shape_queries::identityTransform : scene.transforms[object.transform];
}

// The largest coordinate magnitude of the solid's box in its own coordinates: the scale of its margins.
double sizeOf(const Aabb& box) { return std::max(maxComponent(abs(box.lo)), maxComponent(abs(box.hi))); }

bool isConvexSolid(const auto& shape) {
    using Shape = std::remove_cvref_t<decltype(shape)>;
    if constexpr (std::is_same_v<Shape, Cylinder>)
        return shape.capped;
    else
        return convexSolid<Shape>;
}

// The distance from p to the segment ab (to a, when a and b coincide).
double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double ll = dot(ab, ab);
    const double t = ll > 0 ? std::clamp(dot(p - a, ab) / ll, 0.0, 1.0) : 0.0;
    return length(p - (a + t * ab));
}

// The distance from p to triangle abc: to its plane when p projects into it, else to its nearest
// edge. A degenerate triangle (the glass's walls seen along their axis are segments) is the
// union of its edges. Near an edge, where rounding may put p's projection on either side, the
// two answers differ by far less than the margins.
double triangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const double edges = std::min({segmentDistance(p, a, b), segmentDistance(p, b, c), segmentDistance(p, c, a)});
    const Vec3 n = cross(b - a, c - a);
    const double nn = dot(n, n);
    if (nn > 0 && dot(cross(b - a, p - a), n) >= 0 && dot(cross(c - b, p - b), n) >= 0 && dot(cross(a - c, p - c), n) >= 0)
        return std::min(edges, std::fabs(dot(p - a, n)) / std::sqrt(nn));
    return edges;
}

// Whether triangle v (in the solid's coordinates) lies clear of the solid grown by g: beyond a
// face plane of a box, farther than r + g from a sphere's centre, beyond a cylinder's cap plane
// or, projected along its axis, farther than r + g from the axis (a point of the triangle
// within the grown cylinder would project within that disc).
bool clearOf(const Sphere& s, const Vec3 (&v)[3], double g) {
    return triangleDistance(s.centre, v[0], v[1], v[2]) > s.radius + g;
}
bool clearOf(const Box& box, const Vec3 (&v)[3], double g) {
    for (int a = 0; a < 3; ++a) {
        if (v[0][a] < box.lo[a] - g && v[1][a] < box.lo[a] - g && v[2][a] < box.lo[a] - g) return true;
        if (v[0][a] > box.hi[a] + g && v[1][a] > box.hi[a] + g && v[2][a] > box.hi[a] + g) return true;
    }
    return false;
}
bool clearOf(const Cylinder& cylinder, const Vec3 (&v)[3], double g) {
    Vec3 q[3];
    double h[3];
    for (int i = 0; i < 3; ++i) {
        h[i] = dot(v[i] - cylinder.start, cylinder.axis);
        q[i] = v[i] - cylinder.start - h[i] * cylinder.axis;
    }
    if (std::max({h[0], h[1], h[2]}) < -g || std::min({h[0], h[1], h[2]}) > cylinder.height + g) return true;
    return triangleDistance(Vec3{}, q[0], q[1], q[2]) > cylinder.radius + g;
}

}  // namespace

bool surfaceClearOf(const Scene& scene, std::uint32_t other, std::uint32_t inside) {
    const Object& a = scene.objects[inside];
    const Object& b = scene.objects[other];
    const Transform& aPlace = transformOf(scene, a);
    const Transform& bPlace = transformOf(scene, b);
    return visitShape(scene, a.shape, [&](const auto& solid) {
        using Solid = std::remove_cvref_t<decltype(solid)>;
        if constexpr (!convexSolid<Solid>) {
            return false;
        } else {
            if (!isConvexSolid(solid)) return false;
            const double g = clearMargin * sizeOf(bounds(solid));
            return visitShape(scene, b.shape, [&](const auto& shape) {
                if constexpr (!std::is_same_v<std::remove_cvref_t<decltype(shape)>, MeshInstance>) {
                    return false;
                } else {
                    const MeshGeometry& mesh = scene.meshData[shape.mesh].geometry;
                    for (std::uint32_t k = 0; k < mesh.triangleCount(); ++k) {
                        const TriangleCorners c = cornersOf(mesh, k);
                        const Vec3 v[3] = {aPlace.pointToObject(bPlace.identity ? c.v0 : bPlace.worldFromObject.point(c.v0)),
                                           aPlace.pointToObject(bPlace.identity ? c.v1 : bPlace.worldFromObject.point(c.v1)),
                                           aPlace.pointToObject(bPlace.identity ? c.v2 : bPlace.worldFromObject.point(c.v2))};
                        if (!clearOf(solid, v, g)) return false;
                    }
                    return true;
                }
            });
        }
    });
}

bool startsWithinConvex(const Scene& scene, std::uint32_t inside, const Vec3& p) {
    const Object& a = scene.objects[inside];
    return visitShape(scene, a.shape, [&](const auto& solid) {
        using Solid = std::remove_cvref_t<decltype(solid)>;
        if constexpr (!convexSolid<Solid>) {
            return false;
        } else {
            return isConvexSolid(solid) &&
                   solidDistance(solid, transformOf(scene, a).pointToObject(p)) <= startMargin * sizeOf(bounds(solid));
        }
    });
}

}  // namespace raycast
