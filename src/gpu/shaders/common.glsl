// What every part of the trace program shares: the scene's buffers, the ray and hit records, and
// float helpers. The buffers' layouts mirror src/gpu/scene_buffers.h, which fills them; the
// KIND_*, HAS_* and size defines come from the C++ side (src/gpu/trace_program.cpp).

struct Ray {
    vec3 origin;
    vec3 dir;  // unit for camera, shadow and reflection rays, so t is a distance
};

// The closest hit so far (two-phase hits: only what the normal needs later).
struct Hit {
    float t;
    uint  object;  // index into objects[]
    uint  part;    // cylinder piece; mesh: the triangle's index
    float u, v;    // mesh: barycentric weights of vertices 1 and 2
    vec4  face;    // mesh: (v1 - v0) x (v2 - v0) in the mesh's space, and the largest |coordinate|
                   // of the three vertices (kept at the hit: reading the pack again cost more)
};

struct Material {
    vec4 diffuseShininess;     // diffuse rgb, shininess
    vec4 ambientReflection;    // ambient rgb, reflection
    vec4 specularIor;          // specular rgb, IOR of the inside
    vec4 transmissionFresnel;  // transmission rgb; w: 1 when the Fresnel equations split the weights
    vec4 absorptionPattern;    // Beer's law's absorption per unit length rgb; w: 1 checker pattern
    vec4 diffuse2Scale;        // the checker's odd cells rgb, its cell size
    vec4 map;                  // the DiffuseMap: its first texel (bits; 0xffffffff none), MapScale, width, height (bits)
};

struct Light {
    vec4 positionKind;      // point lights: position; w: 0 point, 1 directional
    vec4 directionRadius;   // directional lights: the unit direction the light travels; w: a disc light's radius
    vec4 intensitySamples;  // intensity rgb; w: a disc light's shadow samples
};

// The header counts the rays cast (a 64-bit sum in two words) and records what a shader could not
// do (status bits, read back after each pass: src/gpu/gpu_renderer.cpp names them).
layout(std430, binding = 0) buffer Objects {
    uint  rayCountLow;
    uint  rayCountHigh;
    uint  status;
    uint  unused;
    uvec4 objects[];  // kind, first vec4 of the shape's record in shapeData, material, unused
};
layout(std430, binding = 1) readonly buffer ShapeData { vec4 shapeData[]; };
layout(std430, binding = 2) readonly buffer Materials { Material materials[]; };
layout(std430, binding = 3) readonly buffer Lights { Light lights[]; };

const uint STATUS_BLOB_TERMS = 1u;  // more blob terms met at one point of a ray than BLOB_TERMS

uniform uint  objectCount;
uniform uint  lightCount;
uniform vec3  background;
uniform int   maxDepth;

const float INF = uintBitsToFloat(0x7f800000u);

vec4 record(uint object, uint k) { return shapeData[objects[object].y + k]; }
uvec4 recordBits(uint object, uint k) { return floatBitsToUint(shapeData[objects[object].y + k]); }

float maxComponent(vec3 v) { return max(v.x, max(v.y, v.z)); }

// The reciprocal of a direction, with components within 1e-30 of zero replaced by +-1e-30 (+ for
// zero): GLSL leaves min and max of NaN undefined, and a finite reciprocal never forms 0 * inf. A
// ray lying in a box's face plane then sees that slab as [0, huge], so it still enters the box.
vec3 safeInverse(vec3 d) {
    const vec3 tiny = vec3(1e-30);
    return 1.0 / mix(d, mix(tiny, -tiny, lessThan(d, vec3(0.0))), lessThan(abs(d), tiny));
}

// float(t) rounded up by a few ulps, so that culling against it is conservative (as the CPU's
// detail::upperFloat does for double distances).
float upperBound(float t) { return t * 1.000001; }
