#include "accel/scene_accel.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "accel/inside_clear.h"
#include "accel/listed_slabs.h"
#include "accel/packet_queries.h"
#include "accel/page_array.h"

namespace raycast {

using namespace shape_queries;

static_assert(SceneAccel::mostListed % 4 == 0 && SceneAccel::mostListed < 32 && SceneBvh::leafSize <= SceneAccel::mostListed,
              "groups of four lanes of double, a leaf's objects among them");

// The one place where an object's transform is applied to a ray (testObject, blocksObject).
inline bool SceneAccel::intersectShapeOf(const Object& o, const Ray& ray, double tMin, double tMax, SurfaceHit& hit,
                                  TraversalScratch& scratch, const TileEntry& entry) const {
    return visitShape(scene_, o.shape, [&](const auto& shape) {
        return intersectShape(inner_, shape, o.shape.index, ray, tMin, tMax, hit, entry, scratch);
    });
}

bool SceneAccel::intersectTransformed(const Object& o, const Transform& t, const Ray& ray, double tMin, double tMax,
                                      SurfaceHit& hit, TraversalScratch& scratch, const TileEntry& entry) const {
    return intersectShapeOf(o, objectRay(t, ray), tMin, tMax, hit, scratch, entry);
}

inline bool SceneAccel::testObject(std::uint32_t object, const Ray& ray, double tMin, double tMax, SurfaceHit& hit,
                            TraversalScratch& scratch, const TileEntry& entry) const {
    const Object& o = scene_.objects[object];
    if (const Transform* t = movingTransform(o)) return intersectTransformed(o, *t, ray, tMin, tMax, hit, scratch, entry);
    return intersectShapeOf(o, ray, tMin, tMax, hit, scratch, entry);
}

inline bool SceneAccel::occludedShapeOf(const Object& o, const Ray& ray, double tMin, double tMax,
                                 TraversalScratch& scratch) const {
    return visitShape(scene_, o.shape, [&](const auto& shape) {
        return occludedShape(inner_, shape, o.shape.index, ray, tMin, tMax, scratch);
    });
}

bool SceneAccel::occludedTransformed(const Object& o, const Transform& t, const Ray& ray, double tMin, double tMax,
                                     TraversalScratch& scratch) const {
    return occludedShapeOf(o, objectRay(t, ray), tMin, tMax, scratch);
}

inline bool SceneAccel::blocksObject(std::uint32_t object, const Ray& ray, double tMin, double tMax,
                              TraversalScratch& scratch) const {
    const Object& o = scene_.objects[object];
    if (const Transform* t = movingTransform(o)) return occludedTransformed(o, *t, ray, tMin, tMax, scratch);
    return occludedShapeOf(o, ray, tMin, tMax, scratch);
}

Ray SceneAccel::objectRay(const Transform& t, const Ray& ray) { return t.rayToObject(ray); }

Aabb SceneAccel::worldBounds(std::uint32_t object) const {
    const Object& o = scene_.objects[object];
    const Transform& t = transformOf(o);
    return visitShape(scene_, o.shape, [&](const auto& shape) {
        using Shape = std::remove_cvref_t<decltype(shape)>;
        if (t.identity) return bounds(shape);
        if constexpr (requires { inner_.of<Shape>().worldBounds(shape, o.shape.index, t); })
            return inner_.of<Shape>().worldBounds(shape, o.shape.index, t);
        else
            return t.boundsToWorld(bounds(shape));
    });
}

namespace {

// The finite world boxes of the bounded objects.
std::vector<Aabb> boundedBoxes(const SceneAccel& accel) {
    std::vector<Aabb> boxes;
    boxes.reserve(accel.boundedObjects().size());
    for (std::uint32_t object : accel.boundedObjects()) boxes.push_back(accel.worldBounds(object));
    return boxes;
}

}  // namespace

SceneAccel::SceneAccel(const Scene& scene) : scene_(scene), inner_(scene) {
    // Every object's box and ball, computed in parallel into arrays of one slot an object whose
    // pages are first touched by the threads that fill them (a million objects' 80 MB of boxes
    // and balls, grown one push at a time on one thread, cost as much as the BVH's build); the
    // unbounded objects are then squeezed out, keeping the bounded ones in order.
    const std::size_t n = scene.objects.size();
    PageArray<Aabb> boxes(n);
    PageArray<Ball> balls(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
            const auto id = static_cast<std::uint32_t>(i);
            boxes[i] = worldBounds(id);
            if (!boxes[i].finite()) continue;
            const Object& o = scene.objects[i];
            balls[i] = visitShape(scene, o.shape, [&](const auto& shape) { return worldBallOf(shape, transformOf(o), boxes[i]); });
        }
    });
    bounded_.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        if (!boxes[i].finite()) {
            unbounded_.push_back(i);
            continue;
        }
        const std::size_t k = bounded_.size();
        boxes[k] = boxes[i];
        balls[k] = balls[i];
        bounded_.push_back(i);
    }
    const std::size_t count = bounded_.size();
    bvh_ = SceneBvh(std::span<const Aabb>(boxes.data(), count), bounded_, std::span<const Ball>(balls.data(), count));
    findInsides(std::span<const Aabb>(boxes.data(), count));
    listFewObjects();
    // Where the packet queries ask the bounded objects in each ray's single-ray order (one
    // object, or a one-leaf tree's in the leaf's order), CSGs may go in packets too
    // (packet_queries::exactInOrder); the BVH's packets visit objects in their own order.
    const bool inOrder = bounded_.size() <= 1 || (listed_.count > 0 && !listed_.nearestFirst);
    packets_ = true;
    for (std::uint32_t i = 0; i < n && packets_; ++i) {
        packets_ = packetExact(i) || (inOrder && visitShape(scene_, scene_.objects[i].shape, [&](const auto& shape) {
                                          return packet_queries::exactInOrder(scene_, shape);
                                      }));
    }
}

void SceneAccel::listFewObjects() {
    const auto list = [&](std::span<const std::uint32_t> objects) {
        for (std::uint32_t object : objects) {
            listed_.push(widenedBox(worldBounds(object)), object);
        }
    };
    const std::size_t n = bounded_.size();
    if (n < 2) return;
    if (n <= SceneBvh::leafSize) {
        // The tree is one leaf under a node of one slot (SceneBvh): its objects in the order it tests them.
        list(bvh_.leafIds(bvh_.node(0).child[0]));
    } else if (n <= mostListed && std::all_of(bounded_.begin(), bounded_.end(), [&](std::uint32_t o) { return packetExact(o); })) {
        list(bounded_);
        listed_.nearestFirst = true;
    }
}

bool SceneAccel::packetExact(std::uint32_t object) const {
    return visitShape(scene_, scene_.objects[object].shape, [](const auto& shape) {
        return packet_queries::packetExact<std::remove_cvref_t<decltype(shape)>>;
    });
}

void SceneAccel::findInsides(std::span<const Aabb> worldBoxes) {
    // Only transmissive objects: rays start inside an object by passing through its surface.
    std::vector<std::uint32_t> queried;  // indices into bounded_
    for (std::uint32_t i = 0; i < bounded_.size(); ++i) {
        const Object& o = scene_.objects[bounded_[i]];
        if (scene_.materials[o.material].transmission != Colour{} && packetExact(bounded_[i])) queried.push_back(i);
    }
    if (queried.empty() || bounded_.size() == 1) return;
    std::vector<Aabb> boxes;
    boxes.reserve(worldBoxes.size());
    for (const Aabb& box : worldBoxes) boxes.push_back(widenedBox(box));
    const std::vector<BoxNeighbours> near = boxNeighbours(boxes, queried);
    insideOf_.assign(scene_.objects.size(), noInside);
    for (std::size_t q = 0; q < queried.size(); ++q) {
        const BoxNeighbours& n = near[q];
        if (n.count == BoxNeighbours::unknown) continue;
        Inside in{boxes[queried[q]], bounded_[queried[q]], n.count, {}};
        bool allExact = true;
        for (std::uint32_t k = 0; k < n.count; ++k) {
            in.objects[k] = bounded_[n.index[k]];
            allExact = allExact && packetExact(in.objects[k]);
        }
        if (!allExact) continue;
        for (std::uint32_t k = 0; k < n.count; ++k)
            if (surfaceClearOf(scene_, in.objects[k], in.object)) in.clear |= 1u << k;
        insideOf_[in.object] = static_cast<std::uint32_t>(inside_.size());
        inside_.push_back(in);
    }
}

const Bvh& SceneAccel::bvh() const {
    std::call_once(binaryOnce_, [&] { binary_ = std::make_unique<Bvh>(boundedBoxes(*this)); });
    return *binary_;
}

// A scene of one bounded object skips its BVH (see occluded); for a kind with tile entries the
// entry is then where the tile's rays enter the object's inner structure, 0 standing for its
// root as it does for the scene BVH's, and TileEntry::nothing for nothing.
TileEntry SceneAccel::entryFor(const Frustum& frustum) const {
    TileEntry entry = bvh_.entryFor(frustum);
    if (entry.ref == TileEntry::nothing || bounded_.size() != 1) return entry;
    entry.ref = 0;  // the lone object's leaf: its root, unless its own structure gives a deeper entry
    // A transformed object's rays start at its root: the frustum would have to be taken into the
    // object's space first.
    const Object& object = scene_.objects[bounded_[0]];
    if (!transformOf(object).identity) return entry;
    const ShapeRef ref = object.shape;
    return visitShape(scene_, ref, [&](const auto& shape) {
        using Shape = std::remove_cvref_t<decltype(shape)>;
        if constexpr (hasTileEntries<Shape>)
            return inner_.of<Shape>().entryFor(shape, ref.index, frustum);
        else
            return entry;
    });
}

bool SceneAccel::intersect(const Ray& ray, double tMin, double tMax, Hit& hit, const TileEntry& entry,
                           TraversalScratch& scratch) const {
    return nearest(ray, tMin, tMax, hit, entry, noInside, scratch);
}

bool SceneAccel::intersectInside(const Ray& ray, double tMin, double tMax, Hit& hit, std::uint32_t inside,
                                 TraversalScratch& scratch) const {
    const std::uint32_t slot = inside < insideOf_.size() ? insideOf_[inside] : noInside;
    return nearest(ray, tMin, tMax, hit, rootEntry, slot != noInside && contains(inside_[slot].box, ray.origin) ? slot : noInside,
                   scratch);
}

bool SceneAccel::intersectObject(std::uint32_t object, const Ray& ray, double tMin, double tMax, SurfaceHit& hit,
                                 TraversalScratch& scratch, const TileEntry& entry) const {
    return testObject(object, ray, tMin, tMax, hit, scratch, entry);
}

bool SceneAccel::nearest(const Ray& ray, double tMin, double tMax, Hit& hit, const TileEntry& entry,
                         std::uint32_t inside, TraversalScratch& scratch) const {
    // Object `object`'s nearest hit with tMin < t < tFar into `into`, from the root or, for a
    // tile's rays, from `start`.
    const auto test = [&](std::uint32_t object, double tFar, SurfaceHit& into, const TileEntry& start)
                          __attribute__((always_inline)) {
        return testObject(object, ray, tMin, tFar, into, scratch, start);
    };
    // Whether listed lane `lane`'s object has an inner structure of its own.
    const auto costly = [&](int lane) {
        return visitShape(scene_, scene_.objects[listed_.object[lane]].shape, [](const auto& shape) {
            return hasInnerStructure<std::remove_cvref_t<decltype(shape)>>;
        });
    };
    bool found = false;
    for (std::uint32_t object : unbounded_) {
        if (test(object, tMax, hit.surface, rootEntry)) {
            tMax = hit.surface.t;
            hit.object = object;
            found = true;
        }
    }
    if (bounded_.size() == 1) {  // see occluded and entryFor
        if (entry.ref == TileEntry::nothing) return found;
        SurfaceHit candidate;
        if (!test(bounded_[0], tMax, candidate, entry)) return found;
        hit.surface = candidate;
        hit.object = bounded_[0];
        return true;
    }
    const auto take = [&](std::uint32_t object, double& tFar) __attribute__((always_inline)) {
        SurfaceHit candidate;
        if (!test(object, tFar, candidate, rootEntry)) return false;
        tFar = candidate.t;
        hit.surface = candidate;
        hit.object = object;
        return true;
    };
    if (inside != noInside) {
        // The ray starts in the object's widened box. When the object has a hit, the way to it
        // lies in that box, so only objects whose boxes overlap it can be hit sooner (findInsides):
        // every other object's hit lies in its own box, which the way never enters.
        // Neighbours clear of a convex object's solid need no asking when the ray starts within it.
        const Inside& in = inside_[inside];
        if (take(in.object, tMax)) {
            const std::uint32_t skipped = in.clear && startsWithinConvex(scene_, in.object, ray.origin) ? in.clear : 0;
            for (std::uint32_t k = 0; k < in.count; ++k)
                if (!(skipped >> k & 1)) take(in.objects[k], tMax);
            return true;
        }
    }
    if (listed_.count > 0) {
        if (entry.ref == TileEntry::nothing) return found;
        double entries[mostListed];
        unsigned lanes = meetsListed(listed_, ray, tMin, tMax, listed_.nearestFirst ? entries : nullptr);
        if (!listed_.nearestFirst) {
            // In the leaf's order, each object with the distance left when its turn comes.
            for (; lanes; lanes &= lanes - 1) found |= take(listed_.object[__builtin_ctz(lanes)], tMax);
            return found;
        }
        // Nearest entry first; a box entered beyond the nearest hit so far, by more than the
        // slab test widens its exits, holds no nearer hit, nor does any box entered later. The
        // hit is the nearest, of equal ones the first in the order of entry and then lane. Of
        // boxes entered at one distance (a ray starting inside several: the water in the
        // tumbler), an object with an inner structure (a mesh's BVH) is asked after the others,
        // so that its search is bounded by their hits: it then takes a hit equal to the nearest
        // so far when its lane comes before the one that gave that hit.
        int best = -1;
        while (lanes) {
            int next = __builtin_ctz(lanes);
            for (unsigned rest = lanes & (lanes - 1); rest; rest &= rest - 1) {
                const int r = __builtin_ctz(rest);
                if (entries[r] < entries[next] || (entries[r] == entries[next] && costly(next) && !costly(r))) next = r;
            }
            if (entries[next] > tMax + std::fabs(tMax) * listedExitWidening) break;
            lanes &= ~(1u << next);
            double bound = tMax;
            if (best > next && entries[best] == entries[next]) bound = std::nextafter(tMax, INFINITY);
            if (take(listed_.object[next], bound)) {
                tMax = bound;
                best = next;
                found = true;
            }
        }
        return found;
    }
    found |= bvh_.intersect(ray, tMin, tMax, take, entry);
    return found;
}

bool SceneAccel::occluded(const Ray& ray, double tMin, double tMax, TraversalScratch& scratch) const {
    const auto blocks = [&](std::uint32_t object) { return blocksObject(object, ray, tMin, tMax, scratch); };
    for (std::uint32_t object : unbounded_)
        if (blocks(object)) return true;
    // A lone object (a scene of one mesh) goes straight to its own test: the BVH's box test
    // would only repeat the object's first cull (docs/meshes.md, "Data and instancing").
    if (bounded_.size() == 1) return blocks(bounded_[0]);
    if (listed_.count > 0) {
        for (unsigned lanes = meetsListed(listed_, ray, tMin, tMax, nullptr); lanes; lanes &= lanes - 1)
            if (blocks(listed_.object[__builtin_ctz(lanes)])) return true;
        return false;
    }
    return bvh_.occluded(ray, tMin, tMax, blocks);
}

}  // namespace raycast
