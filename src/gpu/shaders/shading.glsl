// The shading model of the scene format (src/render/shading.cpp):
//   colour = m.Ambient
//          + sum over visible lights of  m.Diffuse * I * max(0, N.L) + m.Specular * I * max(0, R.V)^m.Shininess
//          + m.Reflection * trace(p, reflect(v, N))     while depth < MaxDepth
// with N turned to face the ray, V = -v, R = 2 (N.L) N - L, hard shadows and Background for
// misses. The reflection is a loop carrying the product of the reflections so far, not recursion.

struct SurfacePoint {
    vec3  p;                // hit point
    vec3  normal;           // unit shading normal, turned to face the ray
    vec3  geometricNormal;  // unit normal as the surface defines it (--aov normal)
    vec3  spawnNormal;      // geometric normal turned to face the ray
    float offset;           // how far spawned rays start off the surface along spawnNormal
    vec3  diffuse;          // the material's diffuse colour, or the surface's own at p
    uint  material;         // the object's material, or the part's (a CSG operand's)
};

SurfacePoint surfacePoint(Ray ray, Hit hit) {
    SurfacePoint sp;
    sp.p = ray.origin + hit.t * ray.dir;
    sp.offset = RELATIVE_OFFSET * (maxComponent(abs(sp.p)) + abs(hit.t) * length(ray.dir));
    vec3 shadingNormal;
    bool smoothed;
    objectSurface(hit, sp.p, sp.geometricNormal, shadingNormal, smoothed, sp.offset, sp.diffuse, sp.material);
    sp.spawnNormal = dot(sp.geometricNormal, ray.dir) > 0.0 ? -sp.geometricNormal : sp.geometricNormal;
    sp.normal = sp.spawnNormal;
    if (smoothed) sp.normal = dot(shadingNormal, sp.spawnNormal) < 0.0 ? -shadingNormal : shadingNormal;
    return sp;
}

uniform int aov;  // 0 colour, 1 normal, 2 depth, 3 object id colour, 4 object index (src/render/renderer.h's Aov)

// src/render/renderer.cpp's objectIdColour: golden-ratio hue steps, in double as there.
vec3 objectIdColour(uint id) {
    const double hue = fract(0.1LF + double(id) * 0.6180339887498949LF) * 6.0LF;
    const float f = float(hue - floor(hue));
    switch (int(hue)) {
        case 0: return vec3(1.0, f, 0.2);
        case 1: return vec3(1.0 - f, 1.0, 0.2);
        case 2: return vec3(0.2, 1.0, f);
        case 3: return vec3(0.2, 1.0 - f, 1.0);
        case 4: return vec3(f, 0.2, 1.0);
        default: return vec3(1.0, 0.2, 1.0 - f);
    }
}

// The light `i` as seen from p: unit direction L to it and its distance (infinite for
// directional lights).
vec3 toLight(uint i, vec3 p, out float distance) {
    const Light light = lights[i];
    if (light.positionKind.w != 0.0) {
        distance = INF;
        return -light.direction.xyz;
    }
    const vec3 L = light.positionKind.xyz - p;
    distance = length(L);
    return L / distance;
}

// The first light from `i` on that faces the surface (N.L > 0, else the surface itself shadows it).
uint nextLitLight(uint i, SurfacePoint sp) {
    for (; i < lightCount; ++i) {
        float distance;
        if (dot(sp.normal, toLight(i, sp.p, distance)) > 0.0) break;
    }
    return i;
}

// Radiance along `ray` (or the AOV of its first hit); `rays` counts every ray cast (primary,
// shadow, reflection). One loop casts every ray, a surface's own ray then its shadow rays, so
// that the scene traversal is one call site (objects.glsl says why).
vec3 radiance(Ray ray, inout uint rays) {
    vec3 colour = vec3(0.0), local = vec3(0.0), V = vec3(0.0), origin = vec3(0.0);
    float weight = 1.0;  // the product of the reflections on the way here
    int depth = 0;
    SurfacePoint sp;
    Material m;
    uint light = 0u;
    bool shadowRay = false;  // the ray being cast is a shadow ray towards `light`
    float lightDistance = INF;
    while (true) {
        ++rays;
        Hit hit;
        const Ray traced = shadowRay ? Ray(origin, toLight(light, sp.p, lightDistance)) : ray;
        const bool found = traceScene(traced, 0.0, shadowRay ? lightDistance : INF, shadowRay, hit);
        if (!shadowRay) {
            if (!found) return aov == 0 ? colour + weight * background : vec3(0.0);
            sp = surfacePoint(ray, hit);
            if (aov == 1) return 0.5 * (sp.geometricNormal + vec3(1.0));
            if (aov == 2) return vec3(hit.t);
            if (aov == 3) return objectIdColour(hit.object);
            if (aov == 4) return vec3(float(hit.object + 1u));  // exact: fewer than 2^24 objects
            m = materials[sp.material];
            origin = sp.p + sp.offset * sp.spawnNormal;  // on the side the ray came from
            V = -ray.dir;
            local = m.ambientReflection.rgb;
            light = nextLitLight(0u, sp);
        } else {
            if (!found) {
                const vec3 L = traced.dir, I = lights[light].intensity.rgb;
                const float nDotL = dot(sp.normal, L);
                local += sp.diffuse * I * nDotL;
                if (m.specular.rgb != vec3(0.0)) {
                    const vec3 R = 2.0 * nDotL * sp.normal - L;
                    const float rDotV = dot(R, V);
                    if (rDotV > 0.0) local += m.specular.rgb * I * pow(rDotV, m.diffuseShininess.w);
                }
            }
            light = nextLitLight(light + 1u, sp);
        }
        shadowRay = light < lightCount;
        if (shadowRay) continue;
        // Every light is done: add the surface's colour and go on along the reflection.
        colour += weight * local;
        const float reflection = m.ambientReflection.w;
        if (!(reflection > 0.0 && depth < maxDepth)) break;
        weight *= reflection;
        ++depth;
        ray = Ray(origin, normalize(reflect(ray.dir, sp.normal)));
    }
    return colour;
}
