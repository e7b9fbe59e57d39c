// Neighbours that a ray from inside a convex object cannot meet before it leaves the object, for
// SceneAccel::intersectInside: a ray that starts in a convex solid A and ends at its first hit on
// A's surface runs within A (the solid holds both ends, so it holds the way between), so an
// object B whose surface stays clear of A's solid has no hit on that way. In the glass scene the
// water is such a solid and the glass around it such a neighbour: the rays inside the water ask
// the glass's triangle BVH for nothing.
//
// Both answers are in A's own coordinates (an affine map keeps segments and convexity), with
// margins in proportion to A's size: the start may lie up to 2^-24 of it outside A (a spawned
// ray's offset tilts it back over the surface at worst by far less), and B's surface must stay
// 2^-16 of it clear of A, far more than the hit points on either surface are off the exact ones.
#pragma once

#include <cstdint>

#include "core/vec.h"
#include "scene/scene.h"

namespace raycast {

// Whether object `inside` is a convex solid (a sphere, a box or a capped cylinder, under any
// transform) and object `other` a mesh whose every triangle lies clear of that solid, grown by
// its margin. Only meshes are checked: their queries are the costly ones, and a check of every
// triangle is linear in the mesh, as its BVH's build is.
bool surfaceClearOf(const Scene& scene, std::uint32_t other, std::uint32_t inside);

// Whether the world point p lies in object `inside`'s convex solid grown by its start margin
// (false for an object that is not a convex solid).
bool startsWithinConvex(const Scene& scene, std::uint32_t inside, const Vec3& p);

}  // namespace raycast
