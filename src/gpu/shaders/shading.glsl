// The shading model of the scene format (src/render/shading.cpp):
//   colour = m.Ambient
//          + sum over visible lights of  m.Diffuse * I * max(0, N.L) + m.Specular * I * max(0, R.V)^m.Shininess
//          + kr * trace(p, reflect(v, N)) + kt * trace(p, refract(v, N, eta))    while depth < MaxDepth
// with N turned to face the ray, V = -v, R = 2 (N.L) N - L, Background for misses; kr and kt the
// Reflection and Transmission, or split by the Fresnel reflectance; shadow rays pass through
// transmissive surfaces, weighted by their Transmission; Beer's law inside absorbing objects; a
// disc light's terms averaged over stratified points of the disc. GLSL has no recursion: the ray
// tree is walked depth first by one loop, with a stack of the refracted rays still to trace.

struct SurfacePoint {
    vec3  p;                // hit point
    vec3  normal;           // unit shading normal, turned to face the ray
    vec3  geometricNormal;  // unit normal as the surface defines it (--aov normal)
    vec3  spawnNormal;      // geometric normal turned to face the ray
    float offset;           // how far spawned rays start off the surface along spawnNormal
    vec3  diffuse;          // the material's diffuse colour, or the surface's own at p
    uint  material;         // index into materials[]: the object's, or the part's (a CSG operand's)
};

// The image maps' texels (SceneBuffers::texels), each image's rows from the top.
layout(binding = 0) uniform samplerBuffer texels;

const uint NO_MAP = 0xffffffffu;

bool hasTexture(Material m) { return m.absorptionPattern.w != 0.0 || floatBitsToUint(m.map.x) != NO_MAP; }

// Texture coordinates at the local point p of the hit (src/geometry/shape.h): the sphere's
// spherical map (geometry/sphere.cpp), a mesh file's own coordinates where it has them, the planar
// map (x, y) of the others.
vec2 textureCoordinates(uint object, Hit hit, vec3 p) {
#if HAS_SPHERE
    if (kindOf(object) == KIND_SPHERE) {
        const vec3 d = p - record(object, 0u).xyz;
        const float r = length(d);
        if (!(r > 0.0)) return vec2(0.0);
        const float u = atan(d.x, -d.z) / 6.28318530717958648;  // 0 on the -z side, +1/4 towards +x
        return vec2(u < 0.0 ? u + 1.0 : u, 0.5 + asin(clamp(d.y / r, -1.0, 1.0)) / 3.14159265358979324);
    }
#endif
#if HAS_MESH
    vec2 uv;
    if (kindOf(object) == KIND_MESH && texcoordsMesh(object, hit, uv)) return uv;
#endif
    return p.xy;
}

// The whole number i wrapped into [0, n), for any sign (the CPU's wrap); float's mod may round to
// n or a little below 0, which the integer remainder puts right.
int wrapTexel(float i, int n) {
    const int k = int(mod(i, float(n))) % n;
    return k < 0 ? k + n : k;
}

// The image at (u, v), bilinear between the four nearest pixel centres, repeating (the CPU's
// sampleBilinear, src/scene/texture.cpp): the centre of column i is at u = (i + 0.5) / width,
// row 0 is the top (v = 1).
vec3 sampleBilinear(Material m, vec2 uv) {
    const int width = int(floatBitsToUint(m.map.z)), height = int(floatBitsToUint(m.map.w));
    const float x = uv.x * float(width) - 0.5, y = (1.0 - uv.y) * float(height) - 0.5;
    const float x0 = floor(x), y0 = floor(y);
    const float fx = x - x0, fy = y - y0;
    const int c0 = wrapTexel(x0, width), c1 = (c0 + 1) % width;
    const int r0 = wrapTexel(y0, height), r1 = (r0 + 1) % height;
    const int first = int(floatBitsToUint(m.map.x));
    const vec3 t00 = texelFetch(texels, first + r0 * width + c0).rgb, t10 = texelFetch(texels, first + r0 * width + c1).rgb;
    const vec3 t01 = texelFetch(texels, first + r1 * width + c0).rgb, t11 = texelFetch(texels, first + r1 * width + c1).rgb;
    return (1.0 - fy) * ((1.0 - fx) * t00 + fx * t10) + fy * ((1.0 - fx) * t01 + fx * t11);
}

// The CPU's texturedDiffuse (src/scene/texture.cpp): Diffuse, or Diffuse2 on the checker's odd
// cells (counted in the object's coordinates), times the DiffuseMap's colour at uv / MapScale.
// The surface hit is hit.operand's (a CSG's operand, or the object), p in world coordinates.
vec3 texturedDiffuse(Material m, Hit hit, vec3 p) {
    const uint object = hit.operand;
    const vec3 local = transformPoint(objects[object].w, p);
    vec3 diffuse = m.diffuseShininess.rgb;
    if (m.absorptionPattern.w != 0.0) {
        const vec3 cell = floor(local / m.diffuse2Scale.w);
        if (mod(cell.x + cell.y + cell.z, 2.0) != 0.0) diffuse = m.diffuse2Scale.rgb;
    }
    if (floatBitsToUint(m.map.x) != NO_MAP) diffuse *= sampleBilinear(m, textureCoordinates(object, hit, local) / m.map.y);
    return diffuse;
}

SurfacePoint surfacePoint(Ray ray, Hit hit) {
    SurfacePoint sp;
    sp.p = ray.origin + hit.t * ray.dir;
    sp.offset = RELATIVE_OFFSET * (maxComponent(abs(sp.p)) + abs(hit.t) * length(ray.dir));
    vec3 shadingNormal;
    bool smoothed;
    objectSurface(hit, sp.p, sp.geometricNormal, shadingNormal, smoothed, sp.offset, sp.diffuse, sp.material);
    if (hasTexture(materials[sp.material])) sp.diffuse = texturedDiffuse(materials[sp.material], hit, sp.p);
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

// Snell's law as src/render/optics.h's refract: the refracted unit direction of the unit
// direction v at the normal n facing it, eta = n_incident / n_transmitted; false on total
// internal reflection. cosI and cosT are the cosines of incidence and transmission.
bool refractRay(vec3 v, vec3 n, float eta, out vec3 t, out float cosI, out float cosT) {
    cosI = clamp(-dot(v, n), 0.0, 1.0);
    const float sin2T = eta * eta * (1.0 - cosI * cosI);
    cosT = 0.0;
    t = vec3(0.0);
    if (sin2T > 1.0) return false;
    cosT = sqrt(1.0 - sin2T);
    t = eta * v + (eta * cosI - cosT) * n;
    return true;
}

// The unpolarised Fresnel reflectance (optics.h's fresnelReflectance): the mean of r_s^2 and r_p^2.
float fresnelReflectance(float cosI, float cosT, float eta) {
    const float s = (eta * cosI - cosT) / (eta * cosI + cosT);
    const float p = (cosI - eta * cosT) / (cosI + eta * cosT);
    const float f = 0.5 * (s * s + p * p);
    return isnan(f) || isinf(f) ? 1.0 : f;  // cos_i = cos_t = 0 (grazing, eta = 1): 0/0
}

// Two unit vectors completing the unit vector n to an orthonormal basis (Duff et al., JCGT
// 2017), as the CPU's orthonormalAround.
void orthonormalAround(vec3 n, out vec3 u, out vec3 v) {
    const float sign = n.z >= 0.0 ? 1.0 : -1.0;
    const float a = -1.0 / (sign + n.z);
    const float b = n.x * n.y * a;
    u = vec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    v = vec3(b, sign + n.y * n.y * a, -n.y);
}

uint lightSamples(uint i) { return lights[i].directionRadius.w > 0.0 ? uint(lights[i].intensitySamples.w) : 1u; }

// Shadow ray k of light i from p: the unit direction L to the light (for a disc light, to its
// stratified point k, in the pattern of the light and of sample s of the pixel whose pattern key
// is pixelKey, as the CPU's Shader::discLight draws them) and its distance (infinite for directional lights). False when
// the light is behind the surface (the surface itself shadows it) or the disc's centre is p.
bool shadowRayTowards(uint i, uint k, SurfacePoint sp, uvec2 pixelKey, int s, out vec3 L, out float distance) {
    const Light light = lights[i];
    distance = INF;
    L = -light.directionRadius.xyz;
    if (light.positionKind.w == 0.0) {
        vec3 target = light.positionKind.xyz;
#if HAS_DISC_LIGHTS
        if (light.directionRadius.w > 0.0) {
            // The disc faces the shaded point: its plane is perpendicular to the way to its centre.
            const vec3 towards = target - sp.p;
            const float centreDistance = length(towards);
            if (!(centreDistance > 0.0)) return false;
            vec3 u, v;
            orthonormalAround(towards / centreDistance, u, v);
            const uvec2 key = derivedPatternKey(derivedPatternKey(pixelKey, SHADOW_PATTERN, i), SHADOW_PATTERN, uint(s));
            const vec2 d = concentricDisc(stratifiedPoint(key, int(k), int(light.intensitySamples.w)));
            target += light.directionRadius.w * (d.x * u + d.y * v);
        }
#endif
        L = target - sp.p;
        distance = length(L);
        L /= distance;
    }
    return dot(sp.normal, L) > 0.0;
}

// The first shadow ray from (light, k) on, in order of lights then samples, that may reach the
// surface; false when none is left.
bool nextShadowRay(inout uint light, inout uint k, SurfacePoint sp, uvec2 pixelKey, int s, out vec3 L, out float distance) {
    for (; light < lightCount; ++light, k = 0u) {
        const uint samples = lightSamples(light);
        for (; k < samples; ++k)
            if (shadowRayTowards(light, k, sp, pixelKey, s, L, distance)) return true;
    }
    return false;
}

#if HAS_TRANSMISSION
// A refracted ray still to trace, with the product of the weights on the way to it.
struct PendingRay {
    Ray  ray;
    vec3 weight;
    int  depth;
};
#endif

// Radiance along `ray` (or the AOV of its first hit) for sample `s` of the pixel whose pattern key
// is `pixelKey`; `rays` counts every ray cast (primary, shadow, reflected, refracted, each step of
// a shadow ray through glass). One loop casts every ray, a surface's own ray then its shadow rays,
// so that the scene traversal is one call site (objects.glsl says why). The ray tree is walked
// depth first: at a glass surface the reflected ray goes on and the refracted one waits on a
// stack, so the stack holds at most one ray per level (MaxDepth).
vec3 radiance(Ray ray, uvec2 pixelKey, int s, inout uint rays) {
    vec3 colour = vec3(0.0), local = vec3(0.0), V = vec3(0.0), origin = vec3(0.0);
    vec3 weight = vec3(1.0);  // the product of the reflection and transmission weights on the way here
    int depth = 0;
    SurfacePoint sp;
    Material m;
    uint light = 0u, lightSample = 0u;
    bool shadowRay = false;      // the ray being cast is shadow ray lightSample of `light`
    vec3 L = vec3(0.0), through = vec3(1.0), shadowOrigin = vec3(0.0);
    float lightDistance = INF;
#if HAS_TRANSMISSION
    PendingRay pending[RAY_STACK];
    int pendingCount = 0;
#endif
    while (true) {
        ++rays;
        Hit hit;
        const Ray traced = shadowRay ? Ray(shadowOrigin, L) : ray;
        // A shadow ray through glass goes on from each surface it passes, as far as the light is left.
        const float tMax = shadowRay ? lightDistance - dot(shadowOrigin - origin, L) : INF;
        const bool found = tMax > 0.0 && traceScene(traced, 0.0, tMax, shadowRay && !bool(HAS_TRANSMISSION), hit);
        // The one call of surfacePoint too (blobs gather their terms again in it).
        SurfacePoint at;
        if (found && (!shadowRay || bool(HAS_TRANSMISSION))) at = surfacePoint(traced, hit);
        bool nodeDone = false;  // the surface's own colour and its shadow rays are done
        if (!shadowRay) {
            if (!found) {
                if (aov != 0) return vec3(0.0);
                colour += weight * background;
            } else {
                sp = at;
                if (aov == 1) return 0.5 * (sp.geometricNormal + vec3(1.0));
                if (aov == 2) return vec3(hit.t);
                if (aov == 3) return objectIdColour(hit.object);
                if (aov == 4) return vec3(float(hit.object + 1u));  // exact: fewer than 2^24 objects
                m = materials[sp.material];
                origin = sp.p + sp.offset * sp.spawnNormal;  // on the side the ray came from
                V = -ray.dir;
                local = m.ambientReflection.rgb;
                // Light that reached a hit from inside an absorbing object travelled the ray's way
                // inside it (Beer's law): it weighs all that the hit sends back.
                if (m.absorptionPattern.rgb != vec3(0.0) && dot(sp.geometricNormal, ray.dir) > 0.0)
                    weight *= exp(-m.absorptionPattern.rgb * hit.t);
                light = 0u;
                lightSample = 0u;
                // A surface with neither diffuse nor specular colour (clear glass) takes nothing
                // from the lights: its shadow rays are not cast.
                if (sp.diffuse == vec3(0.0) && m.specularIor.rgb == vec3(0.0)) light = lightCount;
            }
        } else {
            bool reached = !found;
#if HAS_TRANSMISSION
            if (found) {
                // Straight on through a transmissive surface, weighted by its Transmission and by
                // Beer's law when it was met from inside; spawned beyond it by its own offset.
                const Material passed = materials[at.material];
                if (passed.transmissionFresnel.rgb != vec3(0.0)) {
                    through *= passed.transmissionFresnel.rgb;
                    if (dot(at.geometricNormal, L) > 0.0 && passed.absorptionPattern.rgb != vec3(0.0))
                        through *= exp(-passed.absorptionPattern.rgb * hit.t);
                    if (maxComponent(through) > 0.0) {
                        shadowOrigin = at.p - at.offset * at.spawnNormal;
                        continue;
                    }
                }
            }
#endif
            if (reached) {
                const vec3 I = lights[light].intensitySamples.rgb * through / float(lightSamples(light));
                const float nDotL = dot(sp.normal, L);
                local += sp.diffuse * I * nDotL;
                if (m.specularIor.rgb != vec3(0.0)) {
                    const vec3 R = 2.0 * nDotL * sp.normal - L;
                    const float rDotV = dot(R, V);
                    if (rDotV > 0.0) local += m.specularIor.rgb * I * pow(rDotV, m.diffuseShininess.w);
                }
            }
            ++lightSample;
        }
        if (found || shadowRay) {
            shadowRay = nextShadowRay(light, lightSample, sp, pixelKey, s, L, lightDistance);
            if (shadowRay) {
                through = vec3(1.0);
                shadowOrigin = origin;
                continue;
            }
            nodeDone = true;
        }
        if (nodeDone) {
            // Every light is done: add the surface's colour and go on along the reflection (and
            // the refraction, which waits on the stack while the reflection is traced).
            colour += weight * local;
            if (depth < maxDepth) {
                vec3 kr = vec3(m.ambientReflection.w);
#if HAS_TRANSMISSION
                bool refracted = false;
                Ray transmittedRay;
                vec3 kt = m.transmissionFresnel.rgb;
                if (kt != vec3(0.0)) {
                    // Entering when the ray meets the side the geometric normal points to.
                    const float eta = dot(sp.geometricNormal, ray.dir) < 0.0 ? 1.0 / m.specularIor.w : m.specularIor.w;
                    vec3 t;
                    float cosI, cosT;
                    if (refractRay(ray.dir, sp.normal, eta, t, cosI, cosT)) {
                        if (m.transmissionFresnel.w != 0.0) {
                            const float f = fresnelReflectance(cosI, cosT, eta);
                            kr += f * kt;
                            kt *= 1.0 - f;
                        }
                        const vec3 dir = normalize(t);
                        // Beyond the surface (the shading normal may tilt a direction back over it: then not).
                        const vec3 side = dot(dir, sp.spawnNormal) < 0.0 ? -sp.spawnNormal : sp.spawnNormal;
                        transmittedRay = Ray(sp.p + sp.offset * side, dir);
                        refracted = true;
                    } else {
                        kr += kt;  // total internal reflection
                    }
                }
#endif
                if (maxComponent(kr) > 0.0) {
#if HAS_TRANSMISSION
                    if (refracted) pending[pendingCount++] = PendingRay(transmittedRay, weight * kt, depth + 1);
#endif
                    weight *= kr;
                    ++depth;
                    ray = Ray(origin, normalize(reflect(ray.dir, sp.normal)));
                    continue;
                }
#if HAS_TRANSMISSION
                if (refracted) {
                    weight *= kt;
                    ++depth;
                    ray = transmittedRay;
                    continue;
                }
#endif
            }
        }
        // This branch of the ray tree is done: on to the refracted ray that waits the longest.
#if HAS_TRANSMISSION
        if (pendingCount == 0) break;
        --pendingCount;
        ray = pending[pendingCount].ray;
        weight = pending[pendingCount].weight;
        depth = pending[pendingCount].depth;
#else
        break;
#endif
    }
    return colour;
}
