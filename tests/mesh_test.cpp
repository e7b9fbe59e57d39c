// Meshes: the watertight test leaves no hole at shared edges and vertices, the 8-wide BVH
// answers what a loop over every triangle answers, instances behave like transformed copies,
// and spawned rays leave a triangle without finding it again at any scale.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "accel/scene_accel.h"
#include "geometry/mesh.h"
#include "geometry/triangle.h"
#include "mesh_fixtures.h"
#include "render/camera.h"

namespace raycast {
namespace {

constexpr double inf = INFINITY;

Vec3 toVec(const Float3& p) { return {p.x, p.y, p.z}; }

// An object of mesh file `mesh` of the scene, placed by `worldFromObject` as the scene builder
// places it: an exact identity leaves the object untransformed.
void placeMeshObject(Scene& scene, std::uint32_t mesh, const Affine& worldFromObject) {
    Object object{{ShapeKind::Mesh, static_cast<std::uint32_t>(scene.meshes.size())}, 0};
    if (!isIdentity(worldFromObject)) {
        object.transform = static_cast<std::uint32_t>(scene.transforms.size());
        scene.transforms.emplace_back(worldFromObject);
    }
    scene.meshes.push_back(placeMesh(scene.meshData[mesh], mesh));
    scene.objects.push_back(object);
}

// One mesh placed by `worldFromObject`, alone in a scene, asked as the renderer asks it: through
// SceneAccel, which builds the triangles' BVH (accel/mesh_accel.h).
struct Placed {
    Scene scene;
    const SceneAccel accel;

    static Scene alone(MeshGeometry g, const Affine& worldFromObject) {
        Scene scene;
        scene.meshData.emplace_back("test", std::move(g));
        placeMeshObject(scene, 0, worldFromObject);
        return scene;
    }
    explicit Placed(MeshGeometry g, const Affine& worldFromObject = {})
        : scene(alone(std::move(g), worldFromObject)), accel(scene) {}

    bool hit(const Ray& ray, SurfaceHit& h, double tMax = inf) const {
        Hit found;
        if (!accel.intersect(ray, 0, tMax, found)) return false;
        h = found.surface;
        return true;
    }
    bool blocked(const Ray& ray, double tMax = inf) const { return accel.occluded(ray, 0, tMax); }
    // The triangle's normal, the normal to shade with and the spawn offset at the hit h, at p.
    SurfaceDetail surface(const Vec3& p, const SurfaceHit& h) const { return accel.surfaceAt({h, 0}, p); }
    bool untransformed() const { return scene.objects[0].transform == Object::untransformed; }
};

// Points on every edge (its ends and interior fractions) of a mesh.
std::vector<Vec3> edgeAndVertexPoints(const MeshGeometry& g) {
    std::vector<Vec3> points;
    for (const Float3& p : g.positions) points.push_back(toVec(p));
    for (std::size_t f = 0; f < g.indices.size(); f += 3)
        for (int k = 0; k < 3; ++k) {
            const Vec3 a = toVec(g.positions[g.indices[f + k]]), b = toVec(g.positions[g.indices[f + (k + 1) % 3]]);
            for (double s : {0.5, 0.25, 1.0 / 3})
                points.push_back(a + s * (b - a));
        }
    return points;
}

TEST(MeshWatertight, RaysAimedAtEdgesAndVerticesNeverMiss) {
    const MeshGeometry g = test::icosphere(3);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-1, 1);
    // Identity, and a transform that makes float rounding of the mesh's coordinates matter.
    for (const Affine& m : {Affine{}, scaleRotateTranslate({3e3, 3e3, 3e3}, {10, 20, 30}, {1e4, -2e4, 5e3})}) {
        const Placed placed(g, m);
        int tested = 0;
        for (const Vec3& local : edgeAndVertexPoints(g)) {
            const Vec3 target = m.point(local);
            const double r = m.linear[0][0] == 1 ? 1 : 3e3;
            // From outside, well in front of the point (no grazing rays), and from inside.
            const Vec3 outside = m.point(3.0 * local + 0.3 * Vec3{jitter(rng), jitter(rng), jitter(rng)});
            const Vec3 inside = m.point(0.5 * Vec3{jitter(rng), jitter(rng), jitter(rng)});
            for (const Vec3& origin : {outside, inside}) {
                SurfaceHit h;
                const Ray ray{origin, normalize(target - origin)};
                ASSERT_TRUE(placed.hit(ray, h)) << "ray from " << origin.x << "," << origin.y << "," << origin.z;
                ASSERT_TRUE(placed.blocked(ray));
                EXPECT_NEAR(h.t, length(target - origin), 1e-3 * r);
                ++tested;
            }
        }
        EXPECT_GT(tested, 10000);
    }
}

TEST(MeshWatertight, RaysAlongCubeEdgesAndThroughCornersHit) {
    const Placed cube(test::cube());
    // Axis-aligned rays that run exactly through edges and vertices of the cube's faces.
    int tested = 0;
    for (double x : {-1.0, 0.0, 1.0})
        for (double y : {-1.0, 0.0, 1.0}) {
            for (const Ray& ray : {Ray{{x, y, -5}, {0, 0, 1}}, Ray{{x, -5, y}, {0, 1, 0}}, Ray{{-5, x, y}, {1, 0, 0}},
                                   Ray{{x * 0.999, y * 0.999, 0}, {0, 0, -1}}}) {
                SurfaceHit h;
                ASSERT_TRUE(cube.hit(ray, h)) << x << " " << y;
                ++tested;
            }
        }
    // Diagonals through the corners and the centre.
    for (const Vec3& d : {Vec3{1, 1, 1}, Vec3{-1, 1, 1}, Vec3{1, -1, 1}, Vec3{1, 1, -1}}) {
        SurfaceHit h;
        ASSERT_TRUE(cube.hit(Ray{{0, 0, 0}, normalize(d)}, h));
        EXPECT_NEAR(h.t, std::sqrt(3.0), 1e-6);
        ASSERT_TRUE(cube.hit(Ray{-5.0 * d, normalize(d)}, h));
        ++tested;
    }
    EXPECT_EQ(tested, 40);
}

TEST(MeshWatertight, RaysFromInsideAlwaysHit) {
    const MeshGeometry sphere = test::icosphere(4);
    const Placed placed(sphere);
    const Placed cube(test::cube());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 200000; ++i) {
        const Vec3 origin = 0.8 * Vec3{u(rng), u(rng), u(rng)} / std::sqrt(3.0);
        Vec3 d;
        do { d = {u(rng), u(rng), u(rng)}; } while (lengthSquared(d) < 1e-4);
        // Snap some directions onto axes and diagonals, which meet edges and vertices often.
        if (i % 4 == 0) d = {std::round(d.x), std::round(d.y), std::round(d.z) + (d == Vec3{} ? 1 : 0)};
        if (d == Vec3{}) d = {0, 0, 1};
        const Ray ray{origin, normalize(d)};
        SurfaceHit h;
        ASSERT_TRUE(placed.hit(ray, h)) << i;
        ASSERT_TRUE(cube.hit(ray, h)) << i;
        ASSERT_TRUE(cube.blocked(ray)) << i;
    }
}

TEST(MeshIntersect, OneTriangleMeshMatchesTriangle) {
    const Triangle tri{{0.3, -1, 2}, {2, 0.5, 1.5}, {-1, 1.5, 2.5}};
    MeshGeometry g;
    for (const Vec3& v : {tri.v0, tri.v1, tri.v2})
        g.positions.push_back({static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)});
    g.indices = {0, 1, 2};
    const Triangle asFloat{toVec(g.positions[0]), toVec(g.positions[1]), toVec(g.positions[2])};
    const Placed placed(std::move(g));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.3, 1.3), o(-5, 5);
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
        const double b1 = u(rng), b2 = u(rng);
        const Vec3 target = asFloat.v0 + b1 * (asFloat.v1 - asFloat.v0) + b2 * (asFloat.v2 - asFloat.v0);
        const Vec3 origin{o(rng), o(rng), o(rng) - 8};
        const Ray ray{origin, normalize(target - origin)};
        SurfaceHit expected, got;
        const bool e = intersect(asFloat, ray, 0, inf, expected);
        const bool m = placed.hit(ray, got);
        const double margin = std::min({b1, b2, 1 - b1 - b2});
        if (std::fabs(margin) < 1e-5) continue;  // too close to an edge for float and double to agree
        ASSERT_EQ(m, e) << i;
        if (!e) continue;
        ++hits;
        EXPECT_NEAR(got.t, expected.t, 1e-9 * expected.t);
        EXPECT_NEAR(got.u, expected.u, 1e-5);
        EXPECT_NEAR(got.v, expected.v, 1e-5);
        EXPECT_EQ(got.part, 0u);
        const Vec3 n = placed.surface(ray.at(got.t), got).normal;
        EXPECT_NEAR(length(n - normalAt(asFloat, {}, expected)), 0, 1e-12);
    }
    EXPECT_GT(hits, 3000);
}

// A soup of random triangles: many overlaps, so nearest-first order matters.
MeshGeometry randomSoup(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-20, 20), off(-1.5f, 1.5f);
    MeshGeometry g;
    for (int i = 0; i < n; ++i) {
        const Float3 c{pos(rng), pos(rng), pos(rng)};
        for (int k = 0; k < 3; ++k) g.positions.push_back({c.x + off(rng), c.y + off(rng), c.z + off(rng)});
        for (int k = 0; k < 3; ++k) g.indices.push_back(static_cast<std::uint32_t>(3 * i + k));
    }
    return g;
}

TEST(MeshBvh, NearestAndAnyHitMatchBruteForce) {
    const MeshGeometry g = randomSoup(20000, 9);
    std::vector<Triangle> triangles;
    for (std::size_t f = 0; f < g.indices.size(); f += 3)
        triangles.push_back({toVec(g.positions[g.indices[f]]), toVec(g.positions[g.indices[f + 1]]), toVec(g.positions[g.indices[f + 2]])});
    const Placed placed(g);
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> pos(-30, 30), dir(-1, 1), len(1, 40);
    int hits = 0, blocked = 0;
    for (int r = 0; r < 3000; ++r) {
        Vec3 d;
        do { d = {dir(rng), dir(rng), dir(rng)}; } while (lengthSquared(d) < 1e-3);
        const Ray ray{{pos(rng), pos(rng), pos(rng)}, normalize(d)};
        double best = inf;
        for (const Triangle& t : triangles) {
            SurfaceHit h;
            if (intersect(t, ray, 0, best, h)) best = h.t;
        }
        SurfaceHit got;
        const bool found = placed.hit(ray, got);
        ASSERT_EQ(found, best < inf) << r;
        if (found) {
            EXPECT_NEAR(got.t, best, 1e-6 * best) << r;
            ++hits;
        }
        const double segment = len(rng);
        const bool expectBlocked = best < segment;
        if (std::fabs(best - segment) > 1e-4) {
            ASSERT_EQ(placed.blocked(ray, segment), expectBlocked) << r;
            blocked += expectBlocked;
        }
    }
    EXPECT_GT(hits, 1000);
    EXPECT_GT(blocked, 300);
}

TEST(MeshBvh, EveryTriangleIsInOneLeafAndBoxesEncloseThem) {
    const MeshGeometry g = randomSoup(30000, 4);
    const TriangleBvh bvh(g);
    std::vector<int> seen(g.triangleCount(), 0);
    for (std::size_t p = 0; p < bvh.packCount(); ++p) {
        std::set<std::uint32_t> lanes(bvh.pack(p).id, bvh.pack(p).id + TrianglePack::lanes);  // padding repeats an id
        for (std::uint32_t id : lanes) ++seen[id];
    }
    for (int count : seen) ASSERT_EQ(count, 1);
    // Each child box encloses the child's box or triangles.
    for (std::size_t n = 0; n < bvh.nodeCount(); ++n) {
        const WideNode& node = bvh.node(n);
        for (int c = 0; c < 8; ++c) {
            if (node.child[c] == TriangleBvh::emptyChild) continue;
            auto inside = [&](int axis, float lo, float hi) {
                EXPECT_LE(node.bounds[2 * axis][c], lo);
                EXPECT_GE(node.bounds[2 * axis + 1][c], hi);
            };
            if (node.child[c] & TriangleBvh::leafBit) {
                const TrianglePack& pack = bvh.pack(node.child[c] & ~TriangleBvh::leafBit);
                for (int lane = 0; lane < TrianglePack::lanes; ++lane)
                    for (int k = 0; k < 3; ++k)
                        for (int a = 0; a < 3; ++a) inside(a, pack.v[k][a][lane], pack.v[k][a][lane]);
            } else {
                const WideNode& inner = bvh.node(node.child[c]);
                for (int k = 0; k < 8; ++k)
                    if (inner.child[k] != TriangleBvh::emptyChild)
                        for (int a = 0; a < 3; ++a) inside(a, inner.bounds[2 * a][k], inner.bounds[2 * a + 1][k]);
            }
        }
    }
}

TEST(MeshBvh, DegenerateInputsBuildAndTrace) {
    // All triangles in one spot (no SAH split possible), and a mesh of one triangle.
    MeshGeometry same;
    same.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    for (int i = 0; i < 1000; ++i) same.indices.insert(same.indices.end(), {0, 1, 2});
    const Placed placed(same);
    SurfaceHit h;
    EXPECT_TRUE(placed.hit({{0.2, 0.2, -1}, {0, 0, 1}}, h));
    EXPECT_NEAR(h.t, 1, 1e-12);
    EXPECT_FALSE(placed.hit({{0.8, 0.8, -1}, {0, 0, 1}}, h));
    const TriangleBvh empty(MeshGeometry{});
    const float o[3] = {0, 0, 0}, d[3] = {0, 0, 1};
    TriangleHit th;
    EXPECT_FALSE(empty.intersect(o, d, 0, INFINITY, th));
    const Frustum frustum({0, 0, -1}, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {0, 0, 1});
    const TileEntry nowhere = empty.entryFor(frustum);
    EXPECT_EQ(nowhere.ref, TriangleBvh::emptyChild);
    EXPECT_FALSE(empty.intersect(o, d, 0, INFINITY, th, nowhere));
    EXPECT_FALSE(empty.occluded(o, d, 0, INFINITY));
}

TEST(MeshInstance, TransformedInstanceMatchesTransformedGeometry) {
    const MeshGeometry g = test::icosphere(3);
    const Affine m = scaleRotateTranslate({2, 0.5, 1.5}, {30, -45, 60}, {3, -1, 7});
    MeshGeometry moved = g;
    for (Float3& p : moved.positions) {
        const Vec3 q = m.point(toVec(p));
        p = {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)};
    }
    const Placed instance(g, m), copy(moved);
    EXPECT_NEAR(instance.accel.worldBounds(0).lo.x, copy.accel.worldBounds(0).lo.x, 1e-5);
    EXPECT_NEAR(instance.accel.worldBounds(0).hi.z, copy.accel.worldBounds(0).hi.z, 1e-5);
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(-1, 1);
    int hits = 0;
    for (int i = 0; i < 5000; ++i) {
        const Vec3 origin = Vec3{3, -1, 7} + 6.0 * Vec3{u(rng), u(rng), u(rng)};
        const Vec3 target = Vec3{3, -1, 7} + 1.5 * Vec3{u(rng), u(rng), u(rng)};
        const Ray ray{origin, normalize(target - origin)};
        SurfaceHit a, b;
        const bool ha = instance.hit(ray, a), hb = copy.hit(ray, b);
        if (ha != hb) {  // only a ray grazing the silhouette may differ, by rounding
            EXPECT_LT(std::min(ha ? a.t : b.t, 100.0), 100.0);
            continue;
        }
        if (!ha) continue;
        ++hits;
        EXPECT_NEAR(a.t, b.t, 1e-5);
        if (a.part == b.part) {
            const Vec3 na = instance.surface(ray.at(a.t), a).normal;
            const Vec3 nb = copy.surface(ray.at(b.t), b).normal;
            EXPECT_NEAR(length(na - nb), 0, 1e-5);
        }
    }
    EXPECT_GT(hits, 2000);
}

// The untransformed fast path (MeshInstance::identity) against the full transform: halving
// the vertices and placing them scaled by 2 changes no rounding anywhere (powers of two scale
// floats and doubles exactly), so every answer must be bit for bit the same.
TEST(MeshInstance, IdentityFastPathMatchesTransformedPath) {
    const MeshGeometry g = test::icosphere(3);
    MeshGeometry half = g;
    for (Float3& p : half.positions) p = {p.x / 2, p.y / 2, p.z / 2};
    const Placed identity(g), scaled(half, scaleRotateTranslate({2, 2, 2}, {0, 0, 0}, {0, 0, 0}));
    ASSERT_TRUE(identity.untransformed());
    ASSERT_FALSE(scaled.untransformed());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
        const Vec3 origin = 3.0 * Vec3{u(rng), u(rng), u(rng)};
        const Ray ray{origin, normalize(Vec3{u(rng), u(rng), u(rng)} - origin)};
        SurfaceHit a, b;
        const bool ha = identity.hit(ray, a), hb = scaled.hit(ray, b);
        ASSERT_EQ(ha, hb);
        EXPECT_EQ(identity.blocked(ray, 2.5), scaled.blocked(ray, 2.5));
        if (!ha) continue;
        ++hits;
        ASSERT_EQ(a.t, b.t);
        ASSERT_EQ(a.part, b.part);
        ASSERT_EQ(a.u, b.u);
        ASSERT_EQ(a.v, b.v);
        const Vec3 p = ray.at(a.t);
        EXPECT_EQ(identity.surface(p, a).normal, scaled.surface(p, b).normal);
        EXPECT_EQ(identity.surface(p, a).offset, scaled.surface(p, b).offset);
    }
    EXPECT_GT(hits, 5000);
}

Scene meshScene() {
    Scene scene;
    scene.meshData.emplace_back("test", test::icosphere(3));
    placeMeshObject(scene, 0, scaleRotateTranslate({1, 2, 1}, {10, 0, 0}, {0, 0, 1}));
    return scene;
}

// A scene of one bounded object skips the object BVH (SceneAccel): a far sphere added to the
// scene puts the mesh back behind the BVH, and the mesh's hits must not change.
TEST(MeshInstance, LoneObjectSceneMatchesSceneWithBvh) {
    Scene lone = meshScene(), two = meshScene();
    two.spheres.push_back({{100, 0, 0}, 1});
    two.objects.push_back({{ShapeKind::Sphere, 0}, 0});
    const SceneAccel a(lone), b(two);
    ASSERT_EQ(b.boundedObjects().size(), 2u);  // both in the BVH
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(-1, 1);
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
        const Vec3 origin = 4.0 * Vec3{u(rng), u(rng), u(rng)};
        const Ray ray{origin, normalize(2.0 * Vec3{u(rng), u(rng), u(rng)} - origin)};
        Hit ha, hb;
        const bool fa = a.intersect(ray, 0, 50, ha), fb = b.intersect(ray, 0, 50, hb);
        ASSERT_EQ(fa, fb);
        EXPECT_EQ(a.occluded(ray, 0, 3), b.occluded(ray, 0, 3));
        if (!fa) continue;
        ++hits;
        ASSERT_EQ(ha.object, hb.object);
        ASSERT_EQ(ha.surface.t, hb.surface.t);
        ASSERT_EQ(ha.surface.part, hb.surface.part);
    }
    EXPECT_GT(hits, 5000);
}

// A tile's primary rays may start where its frustum enters the mesh's BVH (TriangleBvh::entryFor,
// through SceneAccel::entryFor in a scene of one mesh): at a synthetic node holding up to eight
// subtrees, at the one leaf the frustum meets, or nowhere when it meets none of it. Every ray of
// the tile, samples on the tile's border included, must find what it finds from the root, t
// and triangle. Cameras inside the soup, outside it, far from the origin (where the float
// rounding of the ray's origin is largest), and facing a cluster of a few triangles away from
// the soup, which one leaf holds.
TEST(MeshBvh, TileEntryChangesNoHit) {
    MeshGeometry soup = randomSoup(20000, 12);
    for (int i = 0; i < 6; ++i) {
        const auto first = static_cast<std::uint32_t>(soup.positions.size());
        const float x = 60.0f + 0.25f * static_cast<float>(i);
        soup.positions.insert(soup.positions.end(), {{x, -0.5f, 0}, {x + 0.2f, 0.5f, 0.1f}, {x - 0.2f, 0.3f, -0.1f}});
        soup.indices.insert(soup.indices.end(), {first, first + 1, first + 2});
    }
    Scene scene;
    scene.meshData.emplace_back("soup", soup);
    placeMeshObject(scene, 0, Affine{});
    const SceneAccel accel(scene);
    Scene moved;  // transformed: the entry is the root or nothing
    moved.meshData.emplace_back("soup", soup);
    placeMeshObject(moved, 0, scaleRotateTranslate({1, 1, 1}, {0, 0, 0}, {0.5, 0, 0}));
    const SceneAccel movedAccel(moved);
    constexpr int width = 96, height = 64, tile = 8;
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(0, 1);
    int synthetic = 0, single = 0, empty = 0, hits = 0;
    for (const auto& [eye, at] : {std::pair<Vec3, Vec3>{{0, 0, -60}, {0, 0, 0}}, {{3, 2, 1}, {10, -5, 4}},
                                  {{-45, 30, 50}, {5, 0, 0}}, {{1e4, 0, 0}, {0, 0, 0}},
                                  {{60.6, 0, -3}, {60.6, 0, 0}}}) {
        CameraSettings settings;
        settings.position = eye;
        settings.lookAt = at;
        settings.fovY = eye.x > 1e3 ? 0.3 : eye.x > 50 ? 20 : 50;
        const Camera camera(settings, width, height);
        for (int y0 = 0; y0 < height; y0 += tile)
            for (int x0 = 0; x0 < width; x0 += tile) {
                const Frustum frustum = camera.frustumThrough(x0, y0, x0 + tile, y0 + tile);
                const TileEntry entry = accel.entryFor(frustum), movedEntry = movedAccel.entryFor(frustum);
                synthetic += entry.ref == TileEntry::synthetic;
                single += entry.ref != 0 && entry.ref != TileEntry::nothing && entry.ref != TileEntry::synthetic;
                empty += entry.ref == TileEntry::nothing;
                EXPECT_TRUE(movedEntry.ref == 0 || movedEntry.ref == TileEntry::nothing);
                for (int k = 0; k < 24; ++k) {
                    // Corners and edges of the tile, then points inside it.
                    const double px = x0 + (k < 4 ? tile * (k & 1) : k < 8 ? tile * u(rng) : tile * u(rng));
                    const double py = y0 + (k < 4 ? tile * (k >> 1) : k < 8 ? tile * (k & 1) : tile * u(rng));
                    const Ray ray = camera.rayThrough(px, py);
                    for (const SceneAccel* a : {&accel, &movedAccel}) {
                        const TileEntry& e = a == &accel ? entry : movedEntry;
                        Hit fromRoot, fromEntry;
                        const bool found = a->intersect(ray, 0, inf, fromRoot);
                        ASSERT_EQ(e.ref != TileEntry::nothing && a->intersect(ray, 0, inf, fromEntry, e), found);
                        if (!found) continue;
                        ++hits;
                        ASSERT_EQ(fromEntry.surface.t, fromRoot.surface.t);
                        ASSERT_EQ(fromEntry.surface.part, fromRoot.surface.part);
                    }
                }
            }
    }
    // Of 480 tiles: 294 synthetic, 99 at one leaf, 87 empty; 13,442 hits.
    EXPECT_GT(synthetic, 100);
    EXPECT_GT(single, 10);
    EXPECT_GT(empty, 50);
    EXPECT_GT(hits, 5000);
}

// Hits name the BVH leaf lane that holds their triangle's vertices (SurfaceHit::leaf), which
// the normal and the spawn offset read instead of the index array: the same floats.
TEST(MeshShading, LeafVerticesMatchTheIndexedOnes) {
    const Placed placed(test::icosphere(3), scaleRotateTranslate({2, 1, 3}, {10, 20, 30}, {1, 2, 3}));
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1, 1);
    int hits = 0;
    for (int i = 0; i < 5000; ++i) {
        const Vec3 origin = Vec3{1, 2, 3} + 8.0 * Vec3{u(rng), u(rng), u(rng)};
        const Ray ray{origin, normalize(Vec3{1, 2, 3} + Vec3{u(rng), u(rng), u(rng)} - origin)};
        SurfaceHit h;
        if (!placed.hit(ray, h)) continue;
        ++hits;
        ASSERT_GT(h.leaf, 0u);
        SurfaceHit indexed = h;
        indexed.leaf = 0;
        const Vec3 p = ray.at(h.t);
        EXPECT_EQ(placed.surface(p, h).normal, placed.surface(p, indexed).normal);
        EXPECT_EQ(placed.surface(p, h).offset, placed.surface(p, indexed).offset);
    }
    EXPECT_GT(hits, 1000);
}

TEST(MeshShading, SmoothNormalsInterpolateVertexNormals) {
    const Placed placed(test::icosphere(2, true), scaleRotateTranslate({2, 2, 2}, {0, 0, 0}, {0, 0, 0}));
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 d = normalize(Vec3{u(rng), u(rng), u(rng)});
        SurfaceHit h;
        ASSERT_TRUE(placed.hit({{0, 0, 0}, d}, h));
        // The vertex normals of a sphere are its positions, so the interpolated normal is close
        // to the radial direction, much closer than the facet normal.
        const Vec3 flat = placed.surface({}, h).normal;
        const Vec3 smooth = placed.surface({}, h).shadingNormal;
        EXPECT_NEAR(length(smooth), 1, 1e-12);
        EXPECT_LE(length(smooth - d), length(flat - d) + 1e-9);
        EXPECT_LT(length(smooth - d), 0.05);
    }
    // Without normals, shading is flat.
    const Placed flatMesh(test::icosphere(2));
    SurfaceHit h;
    ASSERT_TRUE(flatMesh.hit({{0, 0, 0}, {0.6, 0.8, 0}}, h));
    const Vec3 flat = flatMesh.surface({}, h).normal;
    EXPECT_EQ(flatMesh.surface({}, h).shadingNormal, flat);
}

TEST(MeshShading, SpawnedRaysLeaveWithoutRehitAtAnyScale) {
    // A convex mesh: a ray reflected off the outside, or sent to a light on the lit side of
    // the triangle, must never meet the mesh again.
    const MeshGeometry g = test::icosphere(4);
    for (double scale : {1e-4, 1.0, 1e5})
        for (const Vec3& centre : {Vec3{0, 0, 0}, Vec3{1e4, -3e3, 2e4}}) {
            const Affine m = scaleRotateTranslate({scale, scale * 1.3, scale * 0.7}, {15, 25, 35}, centre * scale);
            const Placed placed(g, m);
            std::mt19937 rng(21);
            std::uniform_real_distribution<double> u(-1, 1);
            int failures = 0, hits = 0;
            for (int i = 0; i < 20000; ++i) {
                const Vec3 eye = m.point(4.0 * normalize(Vec3{u(rng), u(rng), u(rng)}));
                const Vec3 target = m.point(0.9 * Vec3{u(rng), u(rng), u(rng)});
                const Ray ray{eye, normalize(target - eye)};
                SurfaceHit h;
                if (!placed.hit(ray, h)) continue;
                ++hits;
                const Vec3 p = ray.at(h.t);
                Vec3 n = placed.surface(p, h).normal;
                if (dot(n, ray.dir) > 0) n = -n;
                const Vec3 origin = p + placed.surface(p, h).offset * n;
                const Ray reflected{origin, normalize(reflect(ray.dir, n))};
                SurfaceHit again;
                failures += placed.hit(reflected, again);
                // A light far out along a direction on the triangle's outer side.
                const Vec3 light = origin + 10 * scale * normalize(n + 0.8 * Vec3{u(rng), u(rng), u(rng)});
                const Vec3 toLight = light - origin;
                if (dot(toLight, n) > 0) failures += placed.blocked({origin, normalize(toLight)}, length(toLight));
            }
            EXPECT_GT(hits, 10000);
            EXPECT_EQ(failures, 0) << "scale " << scale << " centre " << centre.x;
        }
}

}  // namespace
}  // namespace raycast
