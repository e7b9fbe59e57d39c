// The CSG kind's inner structure (accel/inner_accel.h): its ray queries, answered through its
// operands' own queries (their geometry functions, or their inner structures: a blob operand's
// term BVH), so it asks for all the scene's inner structures and the thread's whole scratch.
//
// A ray's hits on the operands are taken nearest first, one operand's at a time as needed
// (each operand asked again just past its last hit), and the first that lies on the boundary
// of the whole is the CSG's: a hit of an operand counts when, at every operation on its way to
// the root, the other operands leave the hit point on the boundary of the operation (a union's
// others do not hold it inside, an intersection's all hold it, a difference's subtracted ones
// do not hold it, and for a subtracted operand's hit the first holds it inside). Points are
// classified by each operand's solidDistance with its tolerance (geometry/csg.h): within it a
// point is on the surface, in a closed solid and out of an open one, so that coincident
// surfaces (A intersected with A, A minus A) give A and nothing. Shadow and reflection rays
// ask the same query, so they see the combined surface only.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/box_lanes.h"
#include "accel/inner_accel.h"
#include "geometry/csg.h"
#include "scene/scene.h"

namespace raycast {

struct InnerStructures;
struct TraversalScratch;

template <>
class InnerAccel<Csg> {
public:
    // Its queries take the other kinds' structures and the whole scratch (accel/shape_queries.h).
    static constexpr bool asksOtherKinds = true;

    // One operand's next hit along the ray being asked: the ray in the operand's coordinates,
    // the range its query started from and what it found.
    struct Pending {
        std::uint32_t node;
        Ray           local;
        double        from;       // the query's tMin
        SurfaceHit    hit{};
        int           count = 0;  // hits taken so far
        bool          live = false;
    };
    // The thread's operands in flight, kept from query to query so that a query allocates nothing.
    struct Scratch {
        std::vector<Pending> pending;
    };

    explicit InnerAccel(const Scene& scene);

    bool intersect(const Csg& csg, std::uint32_t index, const Ray& ray, double tMin, double tMax, SurfaceHit& hit,
                   const InnerStructures& inner, TraversalScratch& scratch) const;
    bool occluded(const Csg& csg, std::uint32_t index, const Ray& ray, double tMin, double tMax,
                  const InnerStructures& inner, TraversalScratch& scratch) const {
        SurfaceHit ignored;
        return intersect(csg, index, ray, tMin, tMax, ignored, inner, scratch);
    }
    // The hit operand's surface, its normal turned outward of the whole (inward for a subtracted
    // operand), with the operand's material.
    SurfaceDetail surfaceAt(const Csg& csg, std::uint32_t index, const Vec3& p, const SurfaceHit& hit,
                            const Colour& material, const Transform& worldFromObject, const InnerStructures& inner,
                            TraversalScratch& scratch) const;

private:
    const Scene& scene_;
    // Each CSG's operand boxes (Csg::leaves' nodes' boxes, in that order), four to a group, laid
    // out in lanes once rather than for every query.
    std::vector<std::vector<FourBoxes>> leafBoxes_;
    // Each CSG's nodes' classification boxes: outside its box a node's closure holds no point,
    // so the point classification answers "not inside" there without the operands' distances
    // (csg_accel.cpp, reachOf).
    std::vector<std::vector<Aabb>> reach_;
};

}  // namespace raycast
