// Ray queries against the whole scene, as src/accel/scene_accel.cpp answers them: the unbounded
// objects (planes, unclipped quadrics), then the binary BVH over the objects with finite bounds,
// nearest child first. sceneRefs holds the object of each BVH primitive entry, then the unbounded
// objects. Both kinds of candidates go through one call of intersectObject (objects.glsl says why).

struct SceneNode {
    vec3 lo;
    uint offset;  // leaf: first entry in sceneRefs; interior: the left child (right = left + 1)
    vec3 hi;
    uint count;   // primitives in a leaf; 0 marks an interior node
};
layout(std430, binding = 4) readonly buffer SceneNodes { SceneNode sceneNodes[]; };
layout(std430, binding = 5) readonly buffer SceneRefs { uint sceneRefs[]; };

uniform uint sceneNodeCount;   // 0: no bounded object
uniform uint unboundedFirst;   // where the unbounded objects start in sceneRefs
uniform uint unboundedCount;

// Entry distance into the box when the ray crosses it within [tMin, tMax]; the exit distance is
// widened by the slab test's own rounding error (pbrt-v4, 1 + 2 gamma(3)).
bool hitsBox(vec3 lo, vec3 hi, vec3 origin, vec3 invDir, float tMin, float tMax, out float tEntry) {
    const vec3 tl = (lo - origin) * invDir, th = (hi - origin) * invDir;
    const vec3 tNear = min(tl, th), tFar = max(tl, th);
    const float t0 = max(tMin, maxComponent(tNear));
    const float t1 = min(tMax, min(tFar.x, min(tFar.y, tFar.z)));
    tEntry = t0;
    return t0 <= t1 * 1.0000004;
}

// The nearest hit with tMin < t < tMax, or with anyHit (shadow rays) whether there is any.
bool traceScene(Ray ray, float tMin, float tMax, bool anyHit, out Hit hit) {
    hit.t = tMax;
    hit.object = hit.operand = 0xffffffffu;
    hit.part = 0u;
    hit.u = hit.v = 0.0;
    hit.face = vec4(0.0);
    bool found = false;
    const vec3 invDir = safeInverse(ray.dir);
    uint stackNode[SCENE_STACK];
    float stackEntry[SCENE_STACK];
    int top = 0;
    float entry;
    if (sceneNodeCount > 0u && hitsBox(sceneNodes[0].lo, sceneNodes[0].hi, ray.origin, invDir, tMin, upperBound(tMax), entry)) {
        stackNode[0] = 0u;
        stackEntry[0] = entry;
        top = 1;
    }
    uint next = unboundedFirst, end = unboundedFirst + unboundedCount;  // candidates in sceneRefs
    while (true) {
        if (next == end) {
            // On to the next leaf of the BVH whose box starts before the nearest hit so far.
            bool leaf = false;
            while (top > 0 && !leaf) {
                --top;
                if (stackEntry[top] > upperBound(hit.t)) continue;  // a closer hit was found meanwhile
                uint node = stackNode[top];
                while (true) {
                    const SceneNode n = sceneNodes[node];
                    if (n.count > 0u) {
                        next = n.offset;
                        end = n.offset + n.count;
                        leaf = true;
                        break;
                    }
                    const float tFar = upperBound(hit.t);
                    float e0, e1;
                    const uint left = n.offset;
                    const bool h0 = hitsBox(sceneNodes[left].lo, sceneNodes[left].hi, ray.origin, invDir, tMin, tFar, e0);
                    const bool h1 = hitsBox(sceneNodes[left + 1u].lo, sceneNodes[left + 1u].hi, ray.origin, invDir, tMin, tFar, e1);
                    if (h0 && h1) {
                        const bool leftFirst = e0 <= e1;
                        stackNode[top] = leftFirst ? left + 1u : left;
                        stackEntry[top] = leftFirst ? e1 : e0;
                        ++top;
                        node = leftFirst ? left : left + 1u;
                    } else if (h0) {
                        node = left;
                    } else if (h1) {
                        node = left + 1u;
                    } else {
                        break;
                    }
                }
            }
            if (!leaf) break;
        }
        const uint object = sceneRefs[next++];
        Hit candidate = hit;
        if (intersectObject(object, ray, tMin, hit.t, anyHit, candidate)) {
            hit = candidate;
            hit.object = object;
            found = true;
            if (anyHit) break;
        }
    }
    return found;
}
