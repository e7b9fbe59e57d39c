// Constructive solid geometry (src/accel/csg_accel.cpp, which cites the method): the operands'
// hits along the ray, nearest first and one operand at a time as needed, and the first that lies
// on the boundary of the whole is the CSG's. Points are classified by each operand's signed
// distance (solidDistance below, the CPU's geometry/*.cpp) within a tolerance, so that
// coincident surfaces combine as the sets do. The operands are objects of their own past the
// scene's (objects[]: their kind, record, material and their whole placement, the CSG object's
// after the operand's; the kind's bit 31 when the operand is subtracted an odd number of times,
// its normal then turned inward), never in the scene's BVH.
//
// Record: bits [node base, node count, leaf base, leaf count], [root box lo], [root box hi], in
// the CSG's coordinates. Nodes (two vec4 each, from node base, [0] the root, an operation's
// operands contiguous and after it): bits [op, parent (~0u for the root), first operand node or,
// for an operand, its object, operand count], [tolerance]. Leaves: the operand nodes in file
// order (the order that breaks ties between equal distances, as on the CPU), four per vec4.
// A CSG has at most 32 nodes (one bit each in the classification's masks) and CSG_LEAVES operands.

const uint CSG_OPERAND = 0u, CSG_UNION = 1u, CSG_INTERSECTION = 2u, CSG_DIFFERENCE = 3u;
const int CSG_MAX_HITS = 64;  // hits taken per operand along one ray, as on the CPU

uvec4 csgNode(uint base, uint node) { return floatBitsToUint(shapeData[base + 2u * node]); }
float csgTolerance(uint base, uint node) { return shapeData[base + 2u * node + 1u].x; }
uint csgLeaf(uint object, uint k) { return floatBitsToUint(shapeData[recordBits(object, 0u).z + k / 4u][k & 3u]); }

// The signed distance of q (in the operand's coordinates) from its surface, negative inside.
float solidDistance(uint object, vec3 q) {
    switch (kindOf(object)) {
#if HAS_PLANE
        case KIND_PLANE: return dot(record(object, 0u).xyz, q) + record(object, 0u).w;
#endif
#if HAS_SPHERE
        case KIND_SPHERE: return length(q - record(object, 0u).xyz) - record(object, 0u).w;
#endif
#if HAS_CYLINDER
        case KIND_CYLINDER: {
            const vec4 start = record(object, 0u);
            const vec3 axis = record(object, 1u).xyz - start.xyz;
            const float height = length(axis);
            const vec3 d = q - start.xyz, a = axis / height;
            const float h = dot(d, a);
            return max(max(length(d - h * a) - start.w, -h), h - height);
        }
#endif
#if HAS_QUADRIC
        case KIND_QUADRIC: {
            const vec4 m = quadricApply(record(object, 0u), record(object, 1u), record(object, 2u), q, 1.0);
            const float f = dot(q, m.xyz) + m.w, g = 2.0 * length(m.xyz);
            return g > 0.0 ? f / g : f * INF;
        }
#endif
#if HAS_BLOB
        case KIND_BLOB: return solidDistanceBlob(object, q);
#endif
#if HAS_IMPLICIT
        case KIND_IMPLICIT: {
            const vec4 lo = record(object, 0u), hi = record(object, 1u);
            const vec3 outside = max(lo.xyz - q, q - hi.xyz);
            if (maxComponent(outside) > 0.0) return length(max(outside, vec3(0.0)));
            const vec4 f = implicitValueGradient(floatBitsToUint(lo.w), q);
            const float g = length(f.yzw);
            if (isnan(f.x)) return INF;
            return g > 0.0 && !isinf(g) ? f.x / g : f.x * INF;
        }
#endif
#if HAS_BOX
        case KIND_BOX: {
            const vec3 lo = record(object, 0u).xyz, hi = record(object, 1u).xyz;
            const vec3 d = abs(q - 0.5 * (lo + hi)) - 0.5 * (hi - lo);
            return length(max(d, vec3(0.0))) + min(maxComponent(d), 0.0);
        }
#endif
#if HAS_TORUS
        case KIND_TORUS: {
            const vec4 centreR = record(object, 0u), axisR = record(object, 1u);
            const vec3 d = q - centreR.xyz;
            const float y = dot(d, axisR.xyz);
            return length(vec2(length(d - y * axisR.xyz) - centreR.w, y)) - axisR.w;
        }
#endif
#if HAS_CONE
        case KIND_CONE: {
            const vec4 start = record(object, 0u), axisHeight = record(object, 1u);
            const float k = record(object, 2u).x;
            const vec3 d = q - start.xyz;
            const float h = dot(d, axisHeight.xyz);
            const float rho = length(d - h * axisHeight.xyz);
            return max(max((rho - (start.w + k * h)) / sqrt(1.0 + k * k), -h), h - axisHeight.w);
        }
#endif
        default: return INF;
    }
}

// Bits of the nodes whose solid holds p (world coordinates, on a ray from `origin`): in its
// closure (points within the tolerance of the surface count) and in its interior. Operations
// after their operands: the nodes from the last, each operation's operands contiguous.
void csgClassify(uint base, uint nodeCount, vec3 p, vec3 origin, out uint closed, out uint open) {
    closed = open = 0u;
    for (uint k = nodeCount; k-- > 0u;) {
        const uvec4 n = csgNode(base, k);
        const uint bit = 1u << k;
        bool inClosed, inOpen;
        if (n.x == CSG_OPERAND) {
            const uint at = objects[n.z].w;
            const vec3 q = transformPoint(at, p);
            // The CPU's tolerance, or where larger what float rounding leaves of the hit point in
            // the operand's coordinates: ulps of its coordinates and of the ray's origin there.
            const float magnitude = max(maxComponent(abs(q)), maxComponent(abs(transformPoint(at, origin))));
            const float tolerance = max(csgTolerance(base, k), 64.0 * ULP * magnitude);
            const float d = solidDistance(n.z, q);
            inClosed = d <= tolerance;
            inOpen = d < -tolerance;
        } else {
            const uint operands = ((1u << n.w) - 1u) << n.z;
            const uint first = 1u << n.z, rest = operands & ~first;
            if (n.x == CSG_UNION) {
                inClosed = (closed & operands) != 0u;
                inOpen = (open & operands) != 0u;
            } else if (n.x == CSG_INTERSECTION) {
                inClosed = (closed & operands) == operands;
                inOpen = (open & operands) == operands;
            } else {  // the closure of A - B: A's closure out of B's interior; the interior: A's out of B's closure
                inClosed = (closed & first) != 0u && (open & rest) == 0u;
                inOpen = (open & first) != 0u && (closed & rest) == 0u;
            }
        }
        if (inClosed) closed |= bit;
        if (inOpen) open |= bit;
    }
}

// Whether p on the surface of operand node `node` lies on the boundary of the whole: at every
// operation on its way to the root, the other operands leave it on the operation's boundary.
bool csgOnBoundary(uint base, uint nodeCount, uint node, vec3 p, vec3 origin) {
    uint closed, open;
    csgClassify(base, nodeCount, p, origin, closed, open);
    for (uint child = node; csgNode(base, child).y != 0xffffffffu;) {
        const uint parent = csgNode(base, child).y;
        const uvec4 n = csgNode(base, parent);
        const uint others = (((1u << n.w) - 1u) << n.z) & ~(1u << child);
        if (n.x == CSG_UNION && (open & others) != 0u) return false;  // inside another: inside the union
        if (n.x == CSG_INTERSECTION && (closed & others) != others) return false;
        if (n.x == CSG_DIFFERENCE) {
            const uint first = 1u << n.z;
            if ((others & first) != 0u && (open & first) == 0u) return false;  // a subtracted one's hit outside A
            if ((closed & others & ~first) != 0u) return false;  // inside a subtracted one
        }
        child = parent;
    }
    return true;
}

// The ray's state in the CSG being cast: each operand's next hit (in leaf order), its face, and
// how many of its hits were taken.
float csgT[CSG_LEAVES];
uint  csgPart[CSG_LEAVES];
int   csgTaken[CSG_LEAVES];
uint  csgLive;  // bit k: leaf k has a next hit

// How far past an operand's hit its next query starts: a root finder's root is known to its
// resolution (a 64th of its spawn offset), an analytic kind's exactly.
float csgNextFrom(uint object, Ray local, float t) {
    float offset = 0.0;
#if HAS_IMPLICIT
    if (kindOf(object) == KIND_IMPLICIT) offset = spawnOffsetImplicit(object);
#endif
#if HAS_BLOB
    if (kindOf(object) == KIND_BLOB) offset = spawnOffsetBlob(object);
#endif
    return offset > 0.0 ? t + max(offset / 64.0 / length(local.dir), 4.0 * ULP * abs(t)) : t;
}
