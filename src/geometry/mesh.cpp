#include "geometry/mesh.h"

#include <immintrin.h>

#include <cmath>
#include <numbers>

#include "core/float_round.h"

namespace raycast {
namespace {

// Relative size of spawnOffset: 8 float ulps (2^-23 each) of the largest coordinate the test
// rounds. The triangle test rounds vertex - origin and the shear a few times, each by at most
// half an ulp of that magnitude, which can move the plane it sees by about that much.
constexpr double floatOffset = 0x1.0p-20;

Vec3 toVec3(const Float3& p) { return {p.x, p.y, p.z}; }

struct Corners {
    Vec3 v0, v1, v2;
};
// The vertices from the BVH leaf that held the hit (the same floats as the position array, and
// in cache since the traversal has just read them), or through the index array when the hit
// does not say (SurfaceHit::leaf 0). On the 4.5M-triangle mesh the index and position look-ups
// were two dependent cache misses per hit.
Corners corners(const TriangleMesh& mesh, std::uint32_t triangle, std::uint32_t slot) {
    if (slot > 0) {
        const TrianglePack& p = mesh.bvh.pack((slot - 1) / TrianglePack::lanes);
        const std::uint32_t lane = (slot - 1) % TrianglePack::lanes;
        auto vertex = [&](int k) { return Vec3{p.v[k][0][lane], p.v[k][1][lane], p.v[k][2][lane]}; };
        return {vertex(0), vertex(1), vertex(2)};
    }
    const std::uint32_t* idx = &mesh.geometry.indices[3 * std::size_t{triangle}];
    return {toVec3(mesh.geometry.positions[idx[0]]), toVec3(mesh.geometry.positions[idx[1]]),
            toVec3(mesh.geometry.positions[idx[2]])};
}
Corners corners(const TriangleMesh& mesh, const SurfaceHit& hit) { return corners(mesh, hit.part, hit.leaf); }

// A double converted to float from memory by one 8-byte load. Written out because GCC would
// otherwise gather the three components of a point with one wide load: a ray the caller has
// just stored with narrower writes (a camera ray: 16 + 8 bytes) then waits for the stores to
// retire instead of being forwarded from them (docs/meshes.md, "Data and instancing").
float floatAt(const double& x) { return _mm_cvtss_f32(_mm_cvtsd_ss(_mm_setzero_ps(), _mm_load_sd(&x))); }

// The ray in the mesh's coordinates. Multiplying by an exact identity changes no finite value
// (x * 1 + y * 0 + z * 0 + 0 is x, up to the sign of a zero, which no test below tells apart),
// so an untransformed mesh uses the caller's ray as it is: most meshes are placed that way.
class ObjectRay {
public:
    ObjectRay(const MeshInstance& instance, const Ray& ray)
        : local_(instance.identity ? Ray{} : Ray{instance.objectFromWorld.point(ray.origin), instance.objectFromWorld.vector(ray.dir)}),
          ray_(instance.identity ? ray : local_) {
        for (int a = 0; a < 3; ++a) {
            org[a] = floatAt((&ray_.origin.x)[a]);
            direction[a] = floatAt((&ray_.dir.x)[a]);
        }
    }
    ObjectRay(const ObjectRay&) = delete;  // ray_ may refer to local_

    const Vec3& origin() const { return ray_.origin; }  // double (dir not renormalised: t is the world t)
    const Vec3& dir() const { return ray_.dir; }

    float org[3], direction[3];

private:
    Ray local_;
    const Ray& ray_;
};

Vec3 worldNormal(const MeshInstance& instance, const Vec3& objectNormal) {
    return instance.identity ? objectNormal : instance.objectFromWorld.transposedVector(objectNormal);
}

bool isIdentity(const Affine& a) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (a.linear[r][c] != (r == c ? 1 : 0)) return false;
    return a.offset == Vec3{};
}

// The hit the float traversal found, with t refined on the plane of the float triangle, in
// double: t = ((v0 - o) . n) / (d . n).
bool refine(const TriangleMesh& mesh, const ObjectRay& r, double tMin, double tMax, const TriangleHit& found,
            SurfaceHit& hit) {
    double t = found.t;
    const Corners c = corners(mesh, found.triangle, found.slot + 1);
    const Vec3 n = cross(c.v1 - c.v0, c.v2 - c.v0);
    const double dn = dot(r.dir(), n);
    if (dn != 0) {
        const double refined = dot(c.v0 - r.origin(), n) / dn;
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

Affine inverse(const Affine& a) {
    const auto& m = a.linear;
    const Vec3 c0 = cross({m[0][1], m[1][1], m[2][1]}, {m[0][2], m[1][2], m[2][2]});  // cofactor rows
    const Vec3 c1 = cross({m[0][2], m[1][2], m[2][2]}, {m[0][0], m[1][0], m[2][0]});
    const Vec3 c2 = cross({m[0][0], m[1][0], m[2][0]}, {m[0][1], m[1][1], m[2][1]});
    const double det = m[0][0] * c0.x + m[1][0] * c0.y + m[2][0] * c0.z;
    Affine inv;
    const Vec3 rows[3] = {c0 / det, c1 / det, c2 / det};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) inv.linear[r][c] = rows[r][c];
    inv.offset = -inv.vector(a.offset);
    return inv;
}

Affine compose(const Affine& outer, const Affine& inner) {
    Affine out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            out.linear[r][c] = outer.linear[r][0] * inner.linear[0][c] + outer.linear[r][1] * inner.linear[1][c] +
                               outer.linear[r][2] * inner.linear[2][c];
    out.offset = outer.point(inner.offset);
    return out;
}

Affine scaleRotateTranslate(const Vec3& scale, const Vec3& rotateDegrees, const Vec3& translate) {
    Affine m;
    for (int a = 0; a < 3; ++a) m.linear[a][a] = scale[a];
    for (int axis = 0; axis < 3; ++axis) {
        const double angle = rotateDegrees[axis] * std::numbers::pi / 180;
        const double c = std::cos(angle), s = std::sin(angle);
        const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // the rotated plane: y-z about x, z-x about y, x-y about z
        Affine rotation;
        rotation.linear[i][i] = c;
        rotation.linear[i][j] = -s;
        rotation.linear[j][i] = s;
        rotation.linear[j][j] = c;
        m = compose(rotation, m);
    }
    m.offset = translate;
    return m;
}

TriangleMesh::TriangleMesh(std::string file_, MeshGeometry geometry_)
    : file(std::move(file_)), geometry(std::move(geometry_)), bvh(geometry) {}

MeshInstance placeMesh(const TriangleMesh& mesh, std::uint32_t meshIndex, const Affine& worldFromObject) {
    MeshInstance instance;
    instance.mesh = meshIndex;
    instance.worldFromObject = worldFromObject;
    instance.objectFromWorld = inverse(worldFromObject);
    double frobenius = 0;
    for (const auto& row : worldFromObject.linear)
        for (double x : row) frobenius += x * x;
    instance.worldScale = std::sqrt(frobenius);
    instance.identity = isIdentity(worldFromObject);
    for (const Float3& p : mesh.geometry.positions) instance.worldBounds.grow(worldFromObject.point(toVec3(p)));
    return instance;
}

Aabb bounds(const MeshInstance& instance) { return instance.worldBounds; }

bool intersect(const MeshInstance& instance, const TriangleMesh& mesh, const Ray& ray, double tMin, double tMax,
               SurfaceHit& hit, const TileEntry& start) {
    const ObjectRay r(instance, ray);
    TriangleHit found;
    return mesh.bvh.intersect(r.org, r.direction, static_cast<float>(tMin), upperFloat(tMax), found, start) &&
           refine(mesh, r, tMin, tMax, found, hit);
}

bool intersect(const MeshInstance& instance, const TriangleMesh& mesh, const Ray& ray, double tMin, double tMax,
               SurfaceHit& hit) {
    const ObjectRay r(instance, ray);
    TriangleHit found;
    return mesh.bvh.intersect(r.org, r.direction, static_cast<float>(tMin), upperFloat(tMax), found) &&
           refine(mesh, r, tMin, tMax, found, hit);
}

TileEntry entryFor(const MeshInstance& instance, const TriangleMesh& mesh, const Frustum& frustum) {
    if (instance.identity) return mesh.bvh.entryFor(frustum);
    TileEntry entry;
    entry.ref = mesh.bvh.root();
    return entry;
}

bool occluded(const MeshInstance& instance, const TriangleMesh& mesh, const Ray& ray, double tMin, double tMax) {
    const ObjectRay r(instance, ray);
    // Rounding tMax up may admit a hit just beyond the light: it lies on the light's own
    // position within float precision, and counting it as a shadow is harmless there.
    return mesh.bvh.occluded(r.org, r.direction, static_cast<float>(tMin), upperFloat(tMax));
}

Vec3 normalAt(const MeshInstance& instance, const TriangleMesh& mesh, const Vec3&, const SurfaceHit& hit) {
    const Corners c = corners(mesh, hit);
    return normalize(worldNormal(instance, cross(c.v1 - c.v0, c.v2 - c.v0)));
}

Vec3 smoothNormalAt(const MeshInstance& instance, const TriangleMesh& mesh, const SurfaceHit& hit, const Vec3& flat) {
    const MeshGeometry& g = mesh.geometry;
    const std::uint32_t* idx = &g.indices[3 * std::size_t{hit.part}];
    const Vec3 n = (1 - hit.u - hit.v) * toVec3(g.normals[idx[0]]) + hit.u * toVec3(g.normals[idx[1]]) +
                   hit.v * toVec3(g.normals[idx[2]]);
    const Vec3 world = worldNormal(instance, n);
    const double len = length(world);
    // Opposite normals at the corners can cancel: fall back to the flat normal there.
    if (!(len > 0) || !std::isfinite(len)) return flat;
    return world / len;
}

double spawnOffset(const MeshInstance& instance, const TriangleMesh& mesh, const Vec3& p, const SurfaceHit& hit) {
    const Corners c = corners(mesh, hit);
    const Vec3 local = instance.identity ? p : instance.objectFromWorld.point(p);
    const double magnitude =
        std::max({maxComponent(abs(local)), maxComponent(abs(c.v0)), maxComponent(abs(c.v1)), maxComponent(abs(c.v2))});
    return floatOffset * magnitude * instance.worldScale;
}

}  // namespace raycast
