#include "render/shading.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>

#include "core/spawn_distance.h"
#include "render/optics.h"
#include "render/sampler.h"
#include "render/uninitialised_lanes.h"
#include "scene/texture.h"

namespace raycast {
namespace {

// Two unit vectors completing the unit vector n to an orthonormal basis, without a branch
// on an arbitrary threshold (Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 2017).
struct Orthonormal {
    Vec3 u, v;
};
Orthonormal orthonormalAround(const Vec3& n) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double b = n.x * n.y * a;
    return {{1 + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}};
}

// Light that reached a hit from inside an absorbing object travelled the ray's way inside it
// (the hit is met from the side the geometric normal points away from): Beer's law over it.
Colour absorbed(const Colour& colour, const Material& m, const Ray& ray, const Hit& hit, const SurfacePoint& sp) {
    if (m.absorption == Colour{} || dot(sp.geometricNormal, ray.dir) <= 0) return colour;
    return colour * beerTransmittance(m.absorption, hit.surface.t * length(ray.dir));
}

// Per object, whether shade() of its hits at the ray tree's last depth (depth >= MaxDepth) gives
// exactly black, Colour{} with +0 components, whatever the hit, so that the surface point need
// not be found (at the glass scene's depth 8, a third of its hits are such leaves on the
// glass). There shade() adds the ambient term, the light terms when the surface is lit, and
// Beer's law (absorbed). That is +0 when the surface takes the object's material and its diffuse
// colour (shape_queries::takesObjectSurface: not a CSG's or a blob's), and the material has an
// ambient term of +0s (a -0 would add to a -0 as +0 does not), no diffuse or specular colour and
// no texture (unlit: no light terms), and an absorption that Beer's law turns into a finite
// factor (finite and >= 0: 0 times it stays +0).
std::vector<std::uint8_t> blackLeaves(const SceneAccel& accel) {
    const Scene& scene = accel.scene();
    const auto positiveZero = [](const Colour& c) {
        return c == Colour{} && !std::signbit(c.x) && !std::signbit(c.y) && !std::signbit(c.z);
    };
    const auto finiteNonNegative = [](double a) { return a >= 0 && a < INFINITY; };
    std::vector<std::uint8_t> black(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        const Material& m = scene.materials[o.material];
        const bool objectSurface = visitShape(scene, o.shape, [](const auto& shape) {
            return shape_queries::takesObjectSurface<std::remove_cvref_t<decltype(shape)>>;
        });
        black[i] = objectSurface && positiveZero(m.ambient) && m.diffuse == Colour{} && m.specular == Colour{} &&
                   !hasTexture(m) && finiteNonNegative(m.absorption.x) && finiteNonNegative(m.absorption.y) &&
                   finiteNonNegative(m.absorption.z);
    }
    return black;
}

// A material's reflection weight kr before any Fresnel share of its transmission: Reflection in
// each channel.
Colour reflection(const Material& m) { return {m.reflection, m.reflection, m.reflection}; }

}  // namespace

// Per material, what beyond() does with its hits, fixed by the material alone:
// - Plain: returns the lights' colour unchanged but for the sign of a zero (plainBeyond): no
//   transmission (no refracted ray), a reflection that makes no reflected ray (kr = Reflection in
//   each channel, not > 0) and no absorption (absorbed() returns its colour as it is);
// - Mirror: no transmission and a reflection that makes a reflected ray (kr > 0), so that below
//   the last depth, met from outside, the hit's one further ray is the reflected one, traced from
//   the root (shadeLanes() traces those of a packet's lanes as a packet);
// - Other: anything else (a transmission: refracted rays, Fresnel, total internal reflection).
std::vector<Shader::Beyond> Shader::beyondKinds(const Scene& scene) {
    std::vector<Beyond> kinds(scene.materials.size());
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        const Material& m = scene.materials[i];
        const bool reflects = maxComponent(reflection(m)) > 0;
        const bool transmits = m.transmission != Colour{};
        kinds[i] = !transmits && !reflects && m.absorption == Colour{} ? Beyond::Plain
                   : !transmits && reflects                            ? Beyond::Mirror
                                                                       : Beyond::Other;
    }
    return kinds;
}

SurfacePoint surfacePoint(const SceneAccel& accel, const Ray& ray, const Hit& hit, TraversalScratch& scratch) {
    SurfacePoint sp;
    sp.p = ray.at(hit.surface.t);
    const SurfaceDetail surface = accel.surfaceAt(hit, sp.p, scratch);
    sp.geometricNormal = surface.normal;
    sp.diffuse = surface.diffuse;
    sp.material = surface.material;
    sp.spawnNormal = dot(sp.geometricNormal, ray.dir) > 0 ? -sp.geometricNormal : sp.geometricNormal;
    // The shading normal (smooth, for a mesh with vertex normals) on the side the ray came from;
    // spawned rays still leave along the geometric normal.
    sp.normal = dot(surface.shadingNormal, sp.spawnNormal) < 0 ? -surface.shadingNormal : surface.shadingNormal;
    sp.offset = spawnDistance(sp.p, hit.surface.t, ray.dir, surface.offset);
    return sp;
}

Shader::Shader(const SceneAccel& accel)
    : accel_(accel), scene_(accel.scene()),
      transmissive_(std::any_of(scene_.materials.begin(), scene_.materials.end(),
                                [](const Material& m) { return m.transmission != Colour{}; })),
      blackLeaf_(blackLeaves(accel)), beyond_(beyondKinds(accel.scene())) {}

Colour Shader::trace(const Ray& ray, int depth, std::uint64_t& rays, const TileEntry& entry,
                     TraversalScratch& scratch, SampleId sample) const {
    ++rays;
    Hit hit;
    if (!accel_.intersect(ray, 0.0, INFINITY, hit, entry, scratch)) return scene_.image.background;
    return shade(ray, hit, depth, rays, scratch, sample);
}

Colour Shader::traceInside(const Ray& ray, int depth, std::uint64_t& rays, std::uint32_t inside,
                           TraversalScratch& scratch, SampleId sample) const {
    ++rays;
    Hit hit;
    if (!accel_.intersectInside(ray, 0.0, INFINITY, hit, inside, scratch)) return scene_.image.background;
    return shade(ray, hit, depth, rays, scratch, sample);
}

Colour Shader::visibility(const Vec3& origin, const Vec3& L, double distance, std::uint64_t& rays,
                          TraversalScratch& scratch) const {
    ++rays;
    if (!transmissive_) return accel_.occluded({origin, L}, 0.0, distance, scratch) ? Colour{} : Colour{1, 1, 1};
    // Surface after surface, nearest first, as POV-Ray's shadow rays without photons: straight on
    // through each transmissive one, each spawned beyond the surface by its own offset.
    Colour through{1, 1, 1};
    Ray shadow{origin, L};
    std::uint32_t inside = SceneAccel::noObject;  // the object the shadow ray has entered, if it has
    for (;;) {
        const double left = distance - dot(shadow.origin - origin, L);
        Hit hit;
        if (!(left > 0) || !accel_.intersectInside(shadow, 0.0, left, hit, inside, scratch)) return through;
        const SurfacePoint sp = surfacePoint(accel_, shadow, hit, scratch);
        const Material& m = scene_.materials[sp.material];  // the part's own, for a CSG
        if (m.transmission == Colour{}) return {};
        through = through * m.transmission;
        // Met from inside (the side the geometric normal points away from): the way here was inside.
        if (dot(sp.geometricNormal, L) > 0 && m.absorption != Colour{})
            through = through * beerTransmittance(m.absorption, hit.surface.t);
        if (maxComponent(through) <= 0) return {};
        shadow.origin = sp.p - sp.offset * sp.spawnNormal;
        inside = dot(sp.geometricNormal, L) < 0 ? hit.object : SceneAccel::noObject;
        ++rays;
    }
}

void Shader::addLight(Colour& colour, const Material& m, const SurfacePoint& sp, const Vec3& origin, const Vec3& V,
                      const Vec3& L, double distance, const Colour& intensity, std::uint64_t& rays,
                      TraversalScratch& scratch) const {
    const double nDotL = dot(sp.normal, L);
    if (nDotL <= 0) return;  // the light is behind the surface: the surface itself shadows it
    const Colour through = visibility(origin, L, distance, rays, scratch);
    if (through == Colour{}) return;
    addReaching(colour, m, sp, V, L, nDotL, intensity * through);  // exactly the intensity when nothing is in the way
}

inline void Shader::addReaching(Colour& colour, const Material& m, const SurfacePoint& sp, const Vec3& V, const Vec3& L,
                         double nDotL, const Colour& I) const {
    colour += sp.diffuse * I * nDotL;
    if (m.specular != Colour{}) {
        const Vec3 R = 2.0 * nDotL * sp.normal - L;
        const double rDotV = dot(R, V);
        if (rDotV > 0) colour += m.specular * I * std::pow(rDotV, m.shininess);
    }
}

Colour Shader::discLight(const Light& light, std::size_t index, const Material& m, const SurfacePoint& sp,
                         const Vec3& origin, const Vec3& V, SampleId sample, std::uint64_t& rays,
                         TraversalScratch& scratch) const {
    // The disc faces the shaded point: its plane is perpendicular to the way from p to its centre.
    const Vec3 towards = light.position - sp.p;
    const double centreDistance = length(towards);
    if (!(centreDistance > 0)) return {};
    const Orthonormal disc = orthonormalAround(towards / centreDistance);
    const std::uint64_t key = derivedPatternKey(derivedPatternKey(sample.pixelKey, shadowPattern, index),
                                                shadowPattern, static_cast<std::uint64_t>(sample.sample));
    Colour sum;
    for (int k = 0; k < light.samples; ++k) {
        const DiscPoint d = concentricDisc(stratifiedPoint(key, k, light.samples));
        Vec3 L = light.position + light.radius * (d.x * disc.u + d.y * disc.v) - sp.p;
        const double distance = length(L);
        L = L / distance;
        addLight(sum, m, sp, origin, V, L, distance, light.intensity, rays, scratch);
    }
    return sum / light.samples;
}

Shader::Lit Shader::litAt(const Ray& ray, const Hit& hit, TraversalScratch& scratch) const {
    Lit at{surfacePoint(accel_, ray, hit, scratch), nullptr, {}, -ray.dir, {}, false};
    at.m = &scene_.materials[at.sp.material];
    at.origin = at.sp.p + at.sp.offset * at.sp.spawnNormal;  // on the side the ray came from
    at.colour = at.m->ambient;
    // A surface with neither diffuse nor specular colour (clear glass) takes nothing from the
    // lights: its shadow rays are not cast.
    at.lit = at.sp.diffuse != Colour{} || at.m->specular != Colour{};
    return at;
}

Colour Shader::shade(const Ray& ray, const Hit& hit, int depth, std::uint64_t& rays, TraversalScratch& scratch,
                     SampleId sample) const {
    if (depth >= scene_.image.maxDepth && blackLeaf_[hit.object]) return {};  // see blackLeaves
    Lit at = litAt(ray, hit, scratch);
    for (std::size_t i = 0; at.lit && i < scene_.lights.size(); ++i) {
        const Light& light = scene_.lights[i];
        if (light.isDisc()) {
            at.colour += discLight(light, i, *at.m, at.sp, at.origin, at.V, sample, rays, scratch);
            continue;
        }
        const Way way = towards(light, at.sp.p);
        addLight(at.colour, *at.m, at.sp, at.origin, at.V, way.L, way.distance, light.intensity, rays, scratch);
    }
    return beyond(ray, hit, at, depth, rays, scratch, sample);
}

void Shader::shadePacket(const Ray (&primary)[8], const Hit (&hits)[8], unsigned found, std::uint64_t& rays,
                         TraversalScratch& scratch, const SampleId (&samples)[8], Colour (&colours)[8]) const {
    shadeLanes(primary, hits, found, 0, rays, scratch, samples, colours);
}

// The ray reflected at a hit, as beyond() casts it. Out of line, so that beyond() and
// shadeLanes() round it alike (inlined, the compiler may fuse its products differently in each).
[[gnu::noinline]] Ray Shader::reflectedRay(const Ray& ray, const Lit& at) {
    return {at.origin, normalize(reflect(ray.dir, at.sp.normal))};
}

void Shader::shadeLanes(const Ray (&primary)[8], const Hit (&hits)[8], unsigned found, int depth, std::uint64_t& rays,
                        TraversalScratch& scratch, const SampleId (&samples)[8], Colour (&colours)[8]) const {
    if (transmissive_) {  // shadow rays go on through surfaces, each its own way
        for (unsigned a = found; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            colours[i] = shade(primary[i], hits[i], depth, rays, scratch, samples[i]);
        }
        return;
    }
    if (depth >= scene_.image.maxDepth) {  // as shade(): see blackLeaves
        for (unsigned a = found; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            if (blackLeaf_[hits[i].object]) {
                colours[i] = {};
                found &= ~(1u << i);
            }
        }
    }
    UninitialisedLanes<Lit, 8> lanes;  // the lanes of `found`
    Lit* at = lanes.items;
    unsigned lit = 0;
    for (unsigned a = found; a; a &= a - 1) {
        const int i = __builtin_ctz(a);
        lanes.make(i, [&] { return litAt(primary[i], hits[i], scratch); });
        lit |= unsigned{at[i].lit} << i;
    }
    // Light by light, as shade() adds them; a point or distant light's shadow rays as one packet.
    for (std::size_t k = 0; lit && k < scene_.lights.size(); ++k) {
        const Light& light = scene_.lights[k];
        if (light.isDisc()) {
            for (unsigned a = lit; a; a &= a - 1) {
                Lit& l = at[__builtin_ctz(a)];
                l.colour += discLight(light, k, *l.m, l.sp, l.origin, l.V, samples[__builtin_ctz(a)], rays, scratch);
            }
            continue;
        }
        UninitialisedLanes<Ray, 8> shadowLanes;  // the lanes of `cast`
        Ray (&shadow)[8] = shadowLanes.items;
        double distance[8], nDotL[8];
        unsigned cast = 0;
        for (unsigned a = lit; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            const Way way = towards(light, at[i].sp.p);
            nDotL[i] = dot(at[i].sp.normal, way.L);
            if (nDotL[i] <= 0) continue;  // as addLight: the surface itself shadows it
            shadow[i] = {at[i].origin, way.L};
            distance[i] = way.distance;
            cast |= 1u << i;
        }
        rays += static_cast<unsigned>(__builtin_popcount(cast));
        const unsigned reached = cast & ~accel_.occluded8(shadow, cast, 0.0, distance, scratch);
        for (unsigned a = reached; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            addReaching(at[i].colour, *at[i].m, at[i].sp, at[i].V, shadow[i].dir, nDotL[i],
                        light.intensity * Colour{1, 1, 1});
        }
    }
    // beyond(), but for the lanes of a mirror (a reflection and no transmission) met from
    // outside below the last depth: their reflected rays are traced as a packet (the rays a
    // sphere reflects from neighbouring pixels are as coherent as the primary rays), each hit
    // shaded as trace() shades it, and beyond()'s sum made of each lane's traced colour.
    UninitialisedLanes<Ray, 8> reflectedLanes;  // the lanes of `mirror`
    Ray (&reflected)[8] = reflectedLanes.items;
    unsigned mirror = 0;
    for (unsigned a = found; a; a &= a - 1) {
        const int i = __builtin_ctz(a);
        const Beyond kind = beyond_[at[i].sp.material];
        if (kind == Beyond::Plain) {
            colours[i] = plainBeyond(at[i].colour, depth);
        } else if (kind == Beyond::Mirror && depth < scene_.image.maxDepth &&
                   dot(at[i].sp.geometricNormal, primary[i].dir) < 0) {  // entering, as beyond() tests it
            reflected[i] = reflectedRay(primary[i], at[i]);
            mirror |= 1u << i;
        } else {
            colours[i] = beyond(primary[i], hits[i], at[i], depth, rays, scratch, samples[i]);
        }
    }
    if (!mirror) return;
    rays += static_cast<unsigned>(__builtin_popcount(mirror));  // as trace() counts each
    UninitialisedLanes<Hit, 8> bouncedHits;
    UninitialisedLanes<Colour, 8> tracedLanes;
    Colour (&traced)[8] = tracedLanes.items;
    const unsigned bounced = accel_.intersect8(reflected, mirror, 0.0, INFINITY, bouncedHits.items, rootEntry, scratch);
    shadeLanes(reflected, bouncedHits.items, bounced, depth + 1, rays, scratch, samples, traced);
    for (unsigned a = mirror; a; a &= a - 1) {
        const int i = __builtin_ctz(a);
        const Colour& seen = bounced >> i & 1 ? traced[i] : scene_.image.background;
        colours[i] = beyondSum(at[i], reflection(*at[i].m), &seen, Colour{}, primary[i], hits[i]);
    }
}

Colour Shader::beyond(const Ray& ray, const Hit& hit, const Lit& at, int depth, std::uint64_t& rays,
                      TraversalScratch& scratch, SampleId sample) const {
    const SurfacePoint& sp = at.sp;
    const Material& m = *at.m;
    if (depth >= scene_.image.maxDepth) return absorbed(at.colour, m, ray, hit, sp);

    Colour kr = reflection(m);
    Colour refracted;
    // Rays that go on inside the object hit (refracted into it, reflected within it) ask the
    // scene from there (SceneAccel::intersectInside); the others from the root.
    const bool entering = dot(sp.geometricNormal, ray.dir) < 0;
    if (m.transmission != Colour{}) {
        // Entering when the ray meets the side the geometric normal points to.
        const double eta = entering ? 1 / m.ior : m.ior;
        if (const std::optional<Refraction> t = refract(ray.dir, sp.normal, eta)) {
            Colour kt = m.transmission;
            if (m.fresnel) {
                const double f = fresnelReflectance(t->cosI, t->cosT, eta);
                kr += f * kt;
                kt = (1 - f) * kt;
            }
            const Vec3 dir = normalize(t->direction);
            // Beyond the surface (the shading normal may tilt a direction back over it: then not).
            const Vec3 side = dot(dir, sp.spawnNormal) < 0 ? -sp.spawnNormal : sp.spawnNormal;
            const Ray through{sp.p + sp.offset * side, dir};
            refracted = kt * (entering ? traceInside(through, depth + 1, rays, hit.object, scratch, sample)
                                       : trace(through, depth + 1, rays, rootEntry, scratch, sample));
        } else {
            kr += m.transmission;  // total internal reflection
        }
    }
    if (!(maxComponent(kr) > 0)) return beyondSum(at, kr, nullptr, refracted, ray, hit);
    const Ray reflected = reflectedRay(ray, at);
    const Colour traced = entering ? trace(reflected, depth + 1, rays, rootEntry, scratch, sample)
                                   : traceInside(reflected, depth + 1, rays, hit.object, scratch, sample);
    return beyondSum(at, kr, &traced, refracted, ray, hit);
}

Colour Shader::beyondSum(const Lit& at, const Colour& kr, const Colour* traced, const Colour& refracted, const Ray& ray,
                         const Hit& hit) {
    Colour colour = at.colour;
    if (traced) colour += kr * *traced;
    colour += refracted;
    return absorbed(colour, *at.m, ray, hit, at.sp);
}

}  // namespace raycast
