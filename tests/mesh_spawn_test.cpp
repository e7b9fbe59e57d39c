// The mesh bench's shadow-ray origin (bench/mesh_spawn.h) is the renderer's, bit for bit:
// surfacePoint's p + offset * spawnNormal, on meshes untransformed, scaled by a power of two and
// rotated and stretched, with and without vertex normals (the spawn normal is the geometric one
// either way), from rays meeting either side; and InnerAccel<MeshInstance>::spawnAt gives
// surfaceAt's normal and offset bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "accel/scene_accel.h"
#include "bench/mesh_spawn.h"
#include "mesh_fixtures.h"
#include "render/shading.h"

namespace raycast {
namespace {

bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Scene oneMesh(MeshGeometry g, const Affine& worldFromObject) {
    Scene scene;
    scene.meshData.emplace_back("test", std::move(g));
    Object object{{ShapeKind::Mesh, 0}, 0};
    if (!isIdentity(worldFromObject)) {
        object.transform = 0;
        scene.transforms.emplace_back(worldFromObject);
    }
    scene.meshes.push_back(placeMesh(scene.meshData[0], 0));
    scene.objects.push_back(object);
    return scene;
}

TEST(MeshSpawn, ShadowOriginIsSurfacePointsBitForBit) {
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> unit(-1, 1);
    int checked = 0, inside = 0, relative = 0;
    for (const bool normals : {false, true}) {
        for (const Affine& m : {Affine{}, scaleRotateTranslate({2, 2, 2}, {0, 0, 0}, {0, 0, 0}),
                                scaleRotateTranslate({3e3, 1.5e3, 7e2}, {10, 20, 30}, {1e4, -2e4, 5e3})}) {
            const Scene scene = oneMesh(test::icosphere(3, normals), m);
            const SceneAccel accel(scene);
            const Vec3 centre = m.point({0, 0, 0});
            const double radius = length(m.vector({1, 0, 0})) + length(m.vector({0, 1, 0})) + length(m.vector({0, 0, 1}));
            for (int k = 0; k < 4000; ++k) {
                // From outside towards a point near the centre, or from inside outwards (hits
                // on the back side: the spawn normal turned), or from far away (the offset
                // then the one relative to the distance along the ray, not the triangle's).
                const bool fromInside = k % 4 == 0, fromFar = k % 4 == 1;
                const Vec3 a = centre + 0.2 * radius * Vec3{unit(rng), unit(rng), unit(rng)};
                const Vec3 b = centre + (fromFar ? 3e3 : 3) * radius * normalize(Vec3{unit(rng), unit(rng), unit(rng)});
                const Ray ray = fromInside ? Ray{a, normalize(b - a)} : Ray{b, normalize(a - b)};
                Hit hit;
                if (!accel.intersect(ray, 0, INFINITY, hit)) continue;
                const SurfacePoint sp = surfacePoint(accel, ray, hit);
                ASSERT_TRUE(sameBits(meshSpawnOrigin(accel, ray, hit), sp.p + sp.offset * sp.spawnNormal))
                    << "ray " << k << " normals " << normals;
                const Transform& t = scene.objects[0].transform == Object::untransformed ? shape_queries::identityTransform
                                                                                         : scene.transforms[0];
                const Vec3 local = t.pointToObject(sp.p);
                const SurfaceDetail d = accel.surfaceAt(hit, sp.p);
                const InnerAccel<MeshInstance>::Spawn s = accel.inner().meshes.spawnAt(scene.meshes[0], local, hit.surface, t);
                ASSERT_TRUE(sameBits(s.normal, d.normal));
                ASSERT_TRUE(sameBits(s.offset, d.offset));
                ++checked;
                inside += fromInside;
                relative += sp.offset != d.offset;
            }
        }
    }
    EXPECT_GT(checked, 20000);
    EXPECT_GT(inside, 5000);
    EXPECT_GT(relative, 5000);
}

}  // namespace
}  // namespace raycast
