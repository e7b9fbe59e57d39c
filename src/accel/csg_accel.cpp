#include "accel/csg_accel.h"

#include <type_traits>
#include <vector>

#include "accel/box_lanes.h"
#include "accel/inner_structures.h"
#include "accel/shape_queries.h"

namespace raycast {
namespace {

using Op = CsgNode::Op;
using shape_queries::identityTransform;

// Hits gathered per operand along one ray, at most: a torus has four, a general implicit may
// have more, and a ray that crosses one operand more often than this sees only its first ones.
constexpr int maxHitsPerOperand = 64;

// Kinds whose solidDistance outside the solid is at least its Euclidean distance over sqrt 2:
// the sphere's and the box's are that distance, the capped cylinder's the larger of its radial
// and axial excesses (the distance is at most sqrt 2 times the larger). A point classified as
// in such an operand's closure (distance <= tolerance) lies within sqrt 2 tolerances of it.
template <class Shape>
constexpr bool distanceBounded = std::is_same_v<Shape, Sphere> || std::is_same_v<Shape, Box> || std::is_same_v<Shape, Cylinder>;

// Boxes (the CSG's coordinates) outside which no point is in a node's closure, so in neither
// its closure nor its interior: an operand of a distance-bounded kind reaches its box widened
// by four tolerances (its own unit, stretched by at most the Frobenius norm of its transform;
// sqrt 2 is needed, the rest covers the rounding of the point's transform and distance, some
// 1e-16 of the coordinates against tolerances of 1e-7 of the operand's size), any other
// operand everywhere; a union reaches its operands' boxes, an intersection their overlap, a
// difference its first operand's. A node's operands come after it in Csg::nodes.
std::vector<Aabb> reachOf(const Scene& scene, const Csg& csg) {
    constexpr double inf = Aabb::inf;
    const Aabb everywhere{{-inf, -inf, -inf}, {inf, inf, inf}};
    std::vector<Aabb> reach(csg.nodes.size(), everywhere);
    for (std::size_t node = csg.nodes.size(); node-- > 0;) {
        const CsgNode& n = csg.nodes[node];
        const auto operand = [&](std::uint32_t i) -> const Aabb& { return reach[csg.operands[n.first + i]]; };
        switch (n.op) {
        case Op::Operand: {
            const bool bounded = visitShape(scene, csg.shapes[n.shape], [](const auto& shape) {
                return distanceBounded<std::remove_cvref_t<decltype(shape)>>;
            });
            if (!bounded || !n.box.finite()) break;
            const double stretch = n.transform == CsgNode::none ? 1.0 : csg.transforms[n.transform].scale;
            const double margin = 4 * n.tolerance * stretch;
            reach[node] = {n.box.lo - Vec3{margin, margin, margin}, n.box.hi + Vec3{margin, margin, margin}};
            break;
        }
        case Op::Union:
            reach[node] = operand(0);
            for (std::uint32_t i = 1; i < n.count; ++i) reach[node].grow(operand(i));
            break;
        case Op::Intersection:
            reach[node] = operand(0);
            for (std::uint32_t i = 1; i < n.count; ++i) reach[node] = intersection(reach[node], operand(i));
            break;
        case Op::Difference:
            reach[node] = operand(0);
            break;
        }
    }
    return reach;
}

struct Classifier {
    const Scene&             scene;
    const Csg&               csg;
    const InnerStructures&   inner;
    const std::vector<Aabb>& reach;

    const Transform& transformOf(const CsgNode& n) const {
        return n.transform == CsgNode::none ? identityTransform : csg.transforms[n.transform];
    }

    template <class F>
    decltype(auto) withOperand(const CsgNode& n, F&& f) const {
        const ShapeRef ref = csg.shapes[n.shape];
        return visitShape(scene, ref, [&](const auto& shape) { return f(shape, ref.index); });
    }

    // Whether p (in the CSG's coordinates) lies in node `node`'s solid: its closure (points on
    // the surface count) or its interior (they do not).
    bool contains(std::uint32_t node, const Vec3& p, bool closed) const {
        // Outside the node's reach nothing holds p (a NaN coordinate is left to the operands).
        const Aabb& box = reach[node];
        if (p.x < box.lo.x || p.x > box.hi.x || p.y < box.lo.y || p.y > box.hi.y || p.z < box.lo.z || p.z > box.hi.z)
            return false;
        const CsgNode& n = csg.nodes[node];
        const auto operand = [&](std::uint32_t i) { return csg.operands[n.first + i]; };
        switch (n.op) {
        case Op::Operand: {
            const Vec3 local = transformOf(n).pointToObject(p);
            const double d = withOperand(n, [&](const auto& shape, std::uint32_t index) {
                return shape_queries::solidDistanceOf(inner, shape, index, local, 100 * n.tolerance);
            });
            return closed ? d <= n.tolerance : d < -n.tolerance;
        }
        case Op::Union:
            for (std::uint32_t i = 0; i < n.count; ++i)
                if (contains(operand(i), p, closed)) return true;
            return false;
        case Op::Intersection:
            for (std::uint32_t i = 0; i < n.count; ++i)
                if (!contains(operand(i), p, closed)) return false;
            return true;
        case Op::Difference:
            // The closure of A minus B is within A's closure and outside B's interior; the
            // interior within A's interior and outside B's closure.
            if (!contains(operand(0), p, closed)) return false;
            for (std::uint32_t i = 1; i < n.count; ++i)
                if (contains(operand(i), p, !closed)) return false;
            return true;
        }
        __builtin_unreachable();
    }

    // Whether a point p on the surface of operand `node` lies on the boundary of the whole.
    bool onBoundary(std::uint32_t node, const Vec3& p) const {
        for (std::uint32_t child = node; csg.nodes[child].parent != CsgNode::none; child = csg.nodes[child].parent) {
            const CsgNode& parent = csg.nodes[csg.nodes[child].parent];
            const std::uint32_t at = csg.nodes[child].position;
            for (std::uint32_t i = 0; i < parent.count; ++i) {
                if (i == at) continue;
                const std::uint32_t other = csg.operands[parent.first + i];
                switch (parent.op) {
                case Op::Union:  // inside another operand the point is inside the union
                    if (contains(other, p, false)) return false;
                    break;
                case Op::Intersection:  // outside another operand it is outside the intersection
                    if (!contains(other, p, true)) return false;
                    break;
                case Op::Difference:
                    if (i == 0 ? !contains(other, p, false) : contains(other, p, true)) return false;
                    break;
                case Op::Operand:
                    __builtin_unreachable();
                }
            }
        }
        return true;
    }
};

}  // namespace

InnerAccel<Csg>::InnerAccel(const Scene& scene) : scene_(scene) {
    leafBoxes_.reserve(scene.csgs.size());
    reach_.reserve(scene.csgs.size());
    for (const Csg& csg : scene.csgs) {
        reach_.push_back(reachOf(scene, csg));
        std::vector<FourBoxes>& groups = leafBoxes_.emplace_back((csg.leaves.size() + 3) / 4);
        for (std::size_t i = 0; i < csg.leaves.size(); ++i) groups[i / 4].push(csg.nodes[csg.leaves[i]].box);
    }
}

bool InnerAccel<Csg>::intersect(const Csg& csg, std::uint32_t index, const Ray& ray, double tMin, double tMax,
                                SurfaceHit& hit, const InnerStructures& inner, TraversalScratch& scratch) const {
    double t0 = tMin, t1 = tMax;
    if (!clipToBox(csg.nodes[0].box, ray, t0, t1)) return false;
    const Classifier classify{scene_, csg, inner, reach_[index]};
    // The operand's next hit after `from`, into `pending`.
    const auto next = [&](Pending& pending) {
        const CsgNode& n = csg.nodes[pending.node];
        pending.live = pending.count < maxHitsPerOperand && classify.withOperand(n, [&](const auto& shape, std::uint32_t index) {
            return shape_queries::intersectShape(inner, shape, index, pending.local, pending.from, tMax, pending.hit, scratch);
        });
    };
    std::vector<Pending>& pending = scratch.of<Csg>().pending;
    pending.clear();
    // The operands whose boxes the ray meets, tested four boxes at a time, each asked for its first hit.
    const std::vector<FourBoxes>& groups = leafBoxes_[index];
    for (std::size_t group = 0; group < groups.size(); ++group) {
        for (unsigned met = clipToBoxes(groups[group], ray, tMin, tMax); met; met &= met - 1) {
            const std::uint32_t node = csg.leaves[4 * group + __builtin_ctz(met)];
            pending.push_back({node, classify.transformOf(csg.nodes[node]).rayToObject(ray), tMin});
            next(pending.back());
            if (!pending.back().live) pending.pop_back();
        }
    }
    while (true) {
        Pending* nearest = nullptr;
        for (Pending& p : pending)
            if (p.live && (!nearest || p.hit.t < nearest->hit.t)) nearest = &p;
        if (!nearest) return false;
        if (classify.onBoundary(nearest->node, ray.at(nearest->hit.t))) {
            const CsgNode& n = csg.nodes[nearest->node];
            // A kind that keeps what its last hit found for the shading of that hit (a blob's
            // terms) is asked for this hit once more: other hits were found since.
            classify.withOperand(n, [&]<class Shape>(const Shape& shape, std::uint32_t index) {
                if constexpr (hasScratch<Shape>) {
                    SurfaceHit again;
                    shape_queries::intersectShape(inner, shape, index, nearest->local, nearest->from, tMax, again, scratch);
                }
            });
            hit = nearest->hit;
            hit.leaf = nearest->node;
            return true;
        }
        // On to the operand's next hit. A root finder's root is known to its resolution (a
        // 64th of its spawn offset), so its next search starts past that.
        const CsgNode& n = csg.nodes[nearest->node];
        const double t = nearest->hit.t;
        nearest->from = classify.withOperand(n, [&](const auto& shape, std::uint32_t) {
            if constexpr (requires { spawnOffset(shape); })
                return t + spawnOffset(shape) / 64 / length(nearest->local.dir);
            else
                return t;
        });
        ++nearest->count;
        next(*nearest);
    }
}

SurfaceDetail InnerAccel<Csg>::surfaceAt(const Csg& csg, std::uint32_t index, const Vec3& p, const SurfaceHit& hit,
                                         const Colour&, const Transform& worldFromObject,
                                         const InnerStructures& inner, TraversalScratch& scratch) const {
    const Classifier classify{scene_, csg, inner, reach_[index]};
    const CsgNode& n = csg.nodes[hit.leaf];
    const Transform& csgFromOperand = classify.transformOf(n);
    SurfaceDetail d = classify.withOperand(n, [&](const auto& shape, std::uint32_t index) {
        return shape_queries::surfaceOf(inner, shape, index, csgFromOperand.pointToObject(p), hit,
                                        scene_.materials[n.material].diffuse, csgFromOperand, scratch);
    });
    if (!worldFromObject.identity) {
        d.normal = worldFromObject.unitNormalToWorld(d.normal);
        d.shadingNormal = worldFromObject.unitNormalToWorld(d.shadingNormal);
        d.offset *= worldFromObject.scale;
    }
    if (n.flipped) {
        d.normal = -d.normal;
        d.shadingNormal = -d.shadingNormal;
    }
    d.material = n.material;
    return d;
}

}  // namespace raycast
