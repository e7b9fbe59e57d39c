#include "accel/mesh_accel.h"

#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/float_round.h"

namespace raycast {
namespace {

// Relative size of the spawn offset: 8 float ulps (2^-23 each) of the largest coordinate the
// test rounds. The triangle test rounds vertex - origin and the shear a few times, each by at
// most half an ulp of that magnitude, which can move the plane it sees by about that much.
constexpr double floatOffset = 0x1.0p-20;

// The vertices from the BVH leaf that held the hit (the same floats as the position array, and
// in cache since the traversal has just read them), or through the index array when the hit
// does not say (SurfaceHit::leaf 0): on the largest bench mesh the index and position look-ups
// were two dependent cache misses per hit.
TriangleCorners corners(const TriangleMesh& mesh, const TriangleBvh& bvh, std::uint32_t triangle, std::uint32_t slot) {
    if (slot == 0) return cornersOf(mesh.geometry, triangle);
    const TrianglePack& p = bvh.pack((slot - 1) / TrianglePack::lanes);
    const std::uint32_t lane = (slot - 1) % TrianglePack::lanes;
    auto vertex = [&](int k) { return Vec3{p.v[k][0][lane], p.v[k][1][lane], p.v[k][2][lane]}; };
    return {vertex(0), vertex(1), vertex(2)};
}

// A double converted to float from memory by one 8-byte load. Written out because GCC would
// otherwise gather the three components of a point with one wide load: a ray the caller has
// just stored with narrower writes (a camera ray: 16 + 8 bytes) then waits for the stores to
// retire instead of being forwarded from them (docs/meshes.md, "Data and instancing").
float floatAt(const double& x) { return _mm_cvtss_f32(_mm_cvtsd_ss(_mm_setzero_ps(), _mm_load_sd(&x))); }

// The ray in float, for the BVH and the triangle test (the refinement takes the double ray, in
// the mesh's coordinates, dir not renormalised: t is the world t).
struct FloatRay {
    explicit FloatRay(const Ray& ray) {
        for (int a = 0; a < 3; ++a) {
            org[a] = floatAt((&ray.origin.x)[a]);
            direction[a] = floatAt((&ray.dir.x)[a]);
        }
    }
    float org[3], direction[3];
};

// The rays of `active` in float for the triangle BVH's packet queries, each as FloatRay rounds
// it, with its tMax rounded up as the single-ray queries round it.
struct FloatPacket {
    FloatPacket(const Ray* rays, unsigned active, const double (&tMax)[8]) {
        // Straight into the arrays, float by float: through a FloatRay and copies, GCC built
        // each ray's six floats in registers, stored them on the stack and loaded them back
        // (about 45 instructions a ray, 3% of a 70k mesh packet pass's).
        for (unsigned a = active; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            for (int k = 0; k < 3; ++k) {
                org[i][k] = floatAt((&rays[i].origin.x)[k]);
                dir[i][k] = floatAt((&rays[i].dir.x)[k]);
            }
            far[i] = upperFloat(tMax[i]);
        }
    }
    float org[8][3], dir[8][3], far[8] = {};
};

// The hit the float traversal found, with t refined on the plane of the float triangle, in
// double: t = ((v0 - o) . n) / (d . n).
bool refine(const TriangleMesh& mesh, const TriangleBvh& bvh, const Ray& ray, double tMin, double tMax,
            const TriangleHit& found, SurfaceHit& hit) {
    double t = found.t;
    const TriangleCorners c = corners(mesh, bvh, found.triangle, found.slot + 1);
    const Vec3 n = cross(c.v1 - c.v0, c.v2 - c.v0);
    const double dn = dot(ray.dir, n);
    if (dn != 0) {
        const double refined = dot(c.v0 - ray.origin, n) / dn;
        if (refined > tMin && refined < tMax) t = refined;
    }
    if (!(t > tMin && t < tMax)) return false;
    hit.t = t;
    hit.part = found.triangle;
    hit.leaf = found.slot + 1;
    hit.u = found.u;
    hit.v = found.v;
    return true;
}

}  // namespace

InnerAccel<MeshInstance>::InnerAccel(const Scene& scene) : meshes_(scene.meshData) {
    const auto start = std::chrono::steady_clock::now();
    bvhs_.reserve(meshes_.size());
    for (const TriangleMesh& mesh : meshes_) bvhs_.emplace_back(mesh.geometry);
    buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::size_t InnerAccel<MeshInstance>::triangleCount() const {
    std::size_t n = 0;
    for (const TriangleMesh& mesh : meshes_) n += mesh.geometry.triangleCount();
    return n;
}

std::size_t InnerAccel<MeshInstance>::memoryBytes() const {
    std::size_t n = 0;
    for (const TriangleBvh& bvh : bvhs_) n += bvh.memoryBytes();
    return n;
}

bool InnerAccel<MeshInstance>::intersectFrom(const MeshInstance& instance, const Ray& ray, double tMin, double tMax,
                                             SurfaceHit& hit, const TileEntry* entry) const {
    const TriangleMesh& mesh = meshes_[instance.mesh];
    const TriangleBvh& bvh = bvhs_[instance.mesh];
    const FloatRay r(ray);
    TriangleHit found;
    const bool any = entry ? bvh.intersect(r.org, r.direction, static_cast<float>(tMin), upperFloat(tMax), found, *entry)
                           : bvh.intersect(r.org, r.direction, static_cast<float>(tMin), upperFloat(tMax), found);
    return any && refine(mesh, bvh, ray, tMin, tMax, found, hit);
}

bool InnerAccel<MeshInstance>::intersect(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin,
                                         double tMax, SurfaceHit& hit) const {
    return intersectFrom(instance, ray, tMin, tMax, hit, nullptr);
}

bool InnerAccel<MeshInstance>::intersect(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin,
                                         double tMax, SurfaceHit& hit, const TileEntry& entry) const {
    return intersectFrom(instance, ray, tMin, tMax, hit, entry.ref == 0 ? nullptr : &entry);
}

// The mesh's root is the entry 0, as the scene BVH's is (SceneAccel::entryFor).
TileEntry InnerAccel<MeshInstance>::entryFor(const MeshInstance& instance, std::uint32_t, const Frustum& frustum) const {
    const TriangleBvh& bvh = bvhs_[instance.mesh];
    TileEntry entry = bvh.entryFor(frustum);
    if (entry.ref == bvh.root()) entry.ref = 0;
    return entry;
}

bool InnerAccel<MeshInstance>::occluded(const MeshInstance& instance, std::uint32_t, const Ray& ray, double tMin,
                                        double tMax) const {
    const FloatRay r(ray);
    // Rounding tMax up may admit a hit just beyond the light: it lies on the light's own
    // position within float precision, and counting it as a shadow is harmless there.
    return bvhs_[instance.mesh].occluded(r.org, r.direction, static_cast<float>(tMin), upperFloat(tMax));
}

unsigned InnerAccel<MeshInstance>::intersect8(const MeshInstance& instance, std::uint32_t, const Ray* rays,
                                             unsigned active, double tMin, const double (&tMax)[8],
                                             SurfaceHit (&hits)[8], const TileEntry& entry) const {
    const TriangleMesh& mesh = meshes_[instance.mesh];
    const TriangleBvh& bvh = bvhs_[instance.mesh];
    const FloatPacket f(rays, active, tMax);
    TriangleHit found[8];
    const unsigned any = bvh.intersect8(f.org, f.dir, active, static_cast<float>(tMin), f.far, found,
                                        entry.ref == 0 ? nullptr : &entry);
    unsigned refined = 0;
    for (unsigned a = any; a; a &= a - 1) {
        const int i = __builtin_ctz(a);
        // The double ray alone: its float copy has done its work in the packet.
        if (refine(mesh, bvh, rays[i], tMin, tMax[i], found[i], hits[i])) refined |= 1u << i;
    }
    return refined;
}

unsigned InnerAccel<MeshInstance>::occluded8(const MeshInstance& instance, std::uint32_t, const Ray* rays,
                                            unsigned active, double tMin, const double (&tMax)[8]) const {
    const FloatPacket f(rays, active, tMax);
    return bvhs_[instance.mesh].occluded8(f.org, f.dir, active, static_cast<float>(tMin), f.far);
}

namespace {

// The geometric normal and the spawn offset of a hit on `c`, for spawnAt and surfaceAt alike.
[[gnu::always_inline]] inline InnerAccel<MeshInstance>::Spawn spawnOf(const TriangleCorners& c, const Vec3& p,
                                                                     const Transform& worldFromObject) {
    // Normals are transformed before they are normalised: one rounding, and a power-of-two
    // scale changes no bit.
    const Vec3 normal = normalize(worldFromObject.normalToWorld(cross(c.v1 - c.v0, c.v2 - c.v0)));
    const double magnitude =
        std::max({maxComponent(abs(p)), maxComponent(abs(c.v0)), maxComponent(abs(c.v1)), maxComponent(abs(c.v2))});
    return {normal, floatOffset * magnitude * worldFromObject.scale};
}

}  // namespace

InnerAccel<MeshInstance>::Spawn InnerAccel<MeshInstance>::spawnAt(const MeshInstance& instance, const Vec3& p,
                                                                  const SurfaceHit& hit,
                                                                  const Transform& worldFromObject) const {
    return spawnOf(corners(meshes_[instance.mesh], bvhs_[instance.mesh], hit.part, hit.leaf), p, worldFromObject);
}

SurfaceDetail InnerAccel<MeshInstance>::surfaceAt(const MeshInstance& instance, std::uint32_t, const Vec3& p,
                                                  const SurfaceHit& hit, const Colour& material,
                                                  const Transform& worldFromObject) const {
    const TriangleMesh& mesh = meshes_[instance.mesh];
    const Spawn spawn = spawnOf(corners(mesh, bvhs_[instance.mesh], hit.part, hit.leaf), p, worldFromObject);
    SurfaceDetail d;
    d.normal = spawn.normal;
    d.shadingNormal = d.normal;
    if (!mesh.geometry.normals.empty()) {
        const Vec3 world = worldFromObject.normalToWorld(interpolatedNormal(mesh.geometry, hit));
        const double len = length(world);
        // Opposite normals at the corners can cancel: the flat normal stays there.
        if (len > 0 && std::isfinite(len)) d.shadingNormal = world / len;
    }
    d.offset = spawn.offset;
    d.diffuse = material;
    return d;
}

TextureCoordinates InnerAccel<MeshInstance>::textureCoordinates(const MeshInstance& instance, std::uint32_t,
                                                                const Vec3& p, const SurfaceHit& hit) const {
    const MeshGeometry& mesh = meshes_[instance.mesh].geometry;
    return mesh.texcoords.empty() ? planarCoordinates(p) : interpolatedTexcoords(mesh, hit);
}

Aabb InnerAccel<MeshInstance>::worldBounds(const MeshInstance& instance, std::uint32_t,
                                           const Transform& worldFromObject) const {
    Aabb box;
    for (const Float3& v : meshes_[instance.mesh].geometry.positions)
        box.grow(worldFromObject.worldFromObject.point(toVec3(v)));
    return box;
}

}  // namespace raycast
