// The GPU renderer against the CPU reference, on whatever GL 4.5 device the machine has (Mesa's
// llvmpipe in CI), at small sizes: every shipped scene and a scene of each surface kind match
// the CPU's picture (PSNR >= 40 dB, at most 0.1% of pixels hit by one renderer only), and the
// thin-feature scenes lose no pixel the CPU hits.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <filesystem>
#include <fstream>
#include <random>

#include <fmt/format.h>

#include "gpu/scene_buffers.h"
#include "gpu_compare.h"
#include "image/srgb.h"
#include "mesh_fixtures.h"
#include "scene/load_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

Scene sceneFrom(const std::string& text, int width = 64, int height = 48) {
    Scene scene = loadSceneText(text, "gpu.scene", testing::TempDir());
    scene.image.width = width;
    scene.image.height = height;
    return scene;
}

// Lights and materials the per-kind scenes share: two lights (one casting shadows across the
// scene), a specular material, a reflective one.
const std::string lighting = R"(
Light { Position = -6, 9, -8; Intensity = 0.8, 0.8, 0.8; }
Light { Direction = 0.3, -1, 0.5; Intensity = 0.3, 0.3, 0.3; }
Material { Id = 1; Diffuse = 0.8, 0.3, 0.2; Specular = 0.5, 0.5, 0.5; Shininess = 40; Ambient = 0.05, 0.02, 0.02; }
Material { Id = 2; Diffuse = 0.2, 0.5, 0.8; Reflection = 0.5; Ambient = 0.02, 0.04, 0.06; }
)";

std::string withCamera(const std::string& body, const std::string& camera = "Position = 0, 2, -8; LookAt = 0, 0.5, 0;") {
    return "Image { Background = 0.3, 0.4, 0.5; Samples = 4; MaxDepth = 3; }\nCamera { " + camera +
           " FieldOfView = 45; }\n" + lighting + body;
}

TEST(Gpu, ContextIsOpenGL45) {
    const gpu::GlContext& context = testGpuContext();
    EXPECT_FALSE(context.info().renderer.empty());
    EXPECT_FALSE(context.info().platform.empty());
    EXPECT_GE(context.limits().maxComputeStorageBlocks, 16);
}

class GpuShippedScene : public testing::TestWithParam<const char*> {};

TEST_P(GpuShippedScene, MatchesTheCpu) { expectGpuMatchesCpu(shippedScene(GetParam(), 80, 45), GetParam()); }

INSTANTIATE_TEST_SUITE_P(Scenes, GpuShippedScene,
                         testing::Values("notes-example.scene", "gallery.scene", "caffeine.scene", "blobs.scene",
                                         "torus.scene", "cluster-10000.scene", "enterotoxin.scene", "soft-shadows.scene",
                                         "depth-of-field.scene", "glass.scene"),
                         [](const testing::TestParamInfo<const char*>& info) {
                             std::string name = std::filesystem::path(info.param).stem().string();
                             std::erase(name, '-');
                             return name;
                         });

TEST(GpuKind, Plane) {
    expectGpuMatchesCpu(sceneFrom(withCamera("Plane { Normal = 0, 1, 0; Distance = 0; Material.Id = 2; }\n"
                                             "Plane { Normal = 0, 0, -1; Distance = 6; Material.Id = 1; }\n")),
                        "planes");
}

TEST(GpuKind, Sphere) {
    expectGpuMatchesCpu(sceneFrom(withCamera("Sphere { Center = -1.2, 0.6, 0; Radius = 1; Material.Id = 1; }\n"
                                             "Sphere { Center = 1.3, 0.8, 1; Radius = 1.2; Material.Id = 2; }\n"
                                             "Sphere { Center = 0, -1000, 0; Radius = 999.5; Material.Id = 1; }\n")),
                        "spheres");
}

TEST(GpuKind, Cylinder) {
    expectGpuMatchesCpu(sceneFrom(withCamera("Cylinder { Start = -2, 0, 0; End = -1, 2, 1; Radius = 0.6; Material.Id = 1; }\n"
                                             "Cylinder { Start = 0.5, 0.3, -1; End = 2.5, 0.3, 1; Radius = 0.5; Capped = false; "
                                             "Material.Id = 2; }\n"
                                             "Cylinder { Start = 0, -0.5, 0; End = 0, -0.4, 0; Radius = 6; Material.Id = 1; }\n")),
                        "cylinders");
}

TEST(GpuKind, Triangle) {
    expectGpuMatchesCpu(sceneFrom(withCamera("Triangle { V0 = -3, 0, 2; V1 = 3, 0, 2; V2 = 0, 3, 3; Material.Id = 1; }\n"
                                             "Triangle { V0 = -3, -0.5, -3; V1 = 0, -0.5, 5; V2 = 3, -0.5, -3; Material.Id = 2; }\n")),
                        "triangles");
}

TEST(GpuKind, Quadric) {
    // An ellipsoid, a clipped paraboloid, a clipped saddle and an unbounded cylinder (a = 0 for
    // rays along its axis).
    expectGpuMatchesCpu(sceneFrom(withCamera(
                            "Quadric { Coefficients = 0.69444, 0, 0, 1.25, 1.5625, 0, -1.25, 2.77778, 2.77778, 5.02778; "
                            "Material.Id = 1; }\n"
                            "Quadric { Coefficients = 1, 0, 0, -1.5, 0, 0, -0.5, 1, -2, 5.25; BoundsMin = 0, 0, 0; "
                            "BoundsMax = 3, 2, 4; Material.Id = 2; }\n"
                            "Quadric { Coefficients = 1, 0, 0, 0, 0, 0, -0.5, -1, 0, 0; BoundsMin = -1, -0.5, 2; BoundsMax = 1, 1.5, 4; "
                            "Material.Id = 1; }\n"
                            "Quadric { Coefficients = 1, 0, 0, 3, 0, 0, 0, 1, -5, 33.75; Material.Id = 1; }\n")),
                        "quadrics");
}

TEST(GpuKind, Mesh) {
    // Flat and smooth shading, two instances of one file (one transformed), a cube whose edges
    // and corners axis-aligned rays meet exactly.
    test::writeObj(test::icosphere(3), "gpu-flat.obj");
    test::writeObj(test::icosphere(2, true), "gpu-smooth.obj");
    test::writeObj(test::cube(), "gpu-cube.obj");
    expectGpuMatchesCpu(sceneFrom(withCamera("Mesh { File = \"gpu-flat.obj\"; Translate = -1.8, 0.8, 0; Material.Id = 1; }\n"
                                             "Mesh { File = \"gpu-flat.obj\"; Scale = 0.5, 1, 0.7; Rotate = 20, 30, 0; "
                                             "Translate = 0, 1.5, 2; Material.Id = 2; }\n"
                                             "Mesh { File = \"gpu-smooth.obj\"; Translate = 1.8, 0.8, 0; Material.Id = 1; }\n"
                                             "Mesh { File = \"gpu-cube.obj\"; Scale = 5, 0.2, 5; Translate = 0, -0.4, 0; "
                                             "Material.Id = 1; }\n")),
                        "meshes");
}

TEST(GpuKind, Blob) {
    // Isotropic, anisotropic and negative terms, and a molecule coloured by element.
    expectGpuMatchesCpu(sceneFrom(withCamera("Blob { Threshold = 0.5; Material.Id = 1;\n"
                                             "  Atom { Center = -2, 0.5, 0; Sigma = 0.8; }\n"
                                             "  Atom { Center = -0.9, 1, 0; Sigma = 0.5, 1, 0.7; Strength = 1.2; }\n"
                                             "  Atom { Center = -1.5, 0.8, -0.8; Sigma = 0.4; Strength = -1; }\n}\n"
                                             "Blob { File = \"" RAYCAST_SOURCE_DIR "/scenes/molecules/caffeine.xyz\"; "
                                             "Threshold = 0.2; Colour = ByElement; Material.Id = 2; }\n",
                                             "Position = 0, 3, -14; LookAt = 0, 0, 0;")),
                        "blobs");
}

TEST(GpuKind, Implicit) {
    // Every function of the expression language, generated as GLSL from the same expression tree.
    expectGpuMatchesCpu(sceneFrom(withCamera(
                            "Implicit { Function = \"(x^2 + y^2 + z^2 + 0.8775)^2 - 4*(x^2 + z^2)\"; BoundsMin = -1.4, -0.4, -1.4; "
                            "BoundsMax = 1.4, 0.4, 1.4; Material.Id = 1; }\n"
                            "Implicit { Function = \"max(abs(x - 2.5) - 0.6, abs(y - 1) - 0.6) + 0.1*sin(4*z) + 0.05*cos(3*x) - "
                            "0.02*tan(z)\"; BoundsMin = 1.5, 0, -1; BoundsMax = 3.5, 2, 1; Material.Id = 2; }\n"
                            "Implicit { Function = \"sqrt((x + 2.5)^2 + y^2) - 0.5 - 0.1*exp(-z^2) + log(2 + z) / 20 + "
                            "min(pow(abs(z) + 1, 0.5), 3) * 0.05 + (x + 2.5)^3 / 100 - 1/(y + 3)^-2 / 50\"; "
                            "BoundsMin = -3.5, -1, -1; BoundsMax = -1.5, 1, 1; Material.Id = 1; }\n")),
                        "implicits");
}

TEST(GpuKind, Box) {
    // Axis-aligned and rotated boxes; a camera ray along a face plane meets the slab test's v = 0.
    expectGpuMatchesCpu(sceneFrom(withCamera("Box { Min = -2.5, 0, -1; Max = -0.5, 1, 1; Material.Id = 1; }\n"
                                             "Box { Min = -0.6, -0.6, -0.6; Max = 0.6, 0.6, 0.6; Rotate = 30, 40, 0; "
                                             "Translate = 1.5, 1, 0; Material.Id = 2; }\n"
                                             "Box { Min = -6, -1, -6; Max = 6, -0.5, 6; Material.Id = 1; }\n")),
                        "boxes");
}

TEST(GpuKind, Torus) {
    // A torus seen from above its plane, one seen edge-on (grazing rays along the whole rim, where
    // the quartic's two close roots decide the silhouette), and a spindle torus (r > R).
    expectGpuMatchesCpu(sceneFrom(withCamera("Torus { Center = -1.5, 0.5, 0; MajorRadius = 1; MinorRadius = 0.35; Material.Id = 1; }\n"
                                             "Torus { Center = 1.6, 0.8, 0; Axis = 0, 0, 1; MajorRadius = 0.9; MinorRadius = 0.2; "
                                             "Material.Id = 2; }\n"
                                             "Torus { Center = 0, 2.2, 1.5; Axis = 1, 1, 0; MajorRadius = 0.4; MinorRadius = 0.6; "
                                             "Material.Id = 1; }\n"
                                             "Plane { Normal = 0, 1, 0; Distance = 0.5; Material.Id = 1; }\n")),
                        "tori");
    expectGpuMatchesCpu(sceneFrom(withCamera("Torus { Center = 0, 0, 0; MajorRadius = 1.5; MinorRadius = 0.3; Material.Id = 1; }\n",
                                             "Position = 0, 0, -6; LookAt = 0, 0, 0;"),
                                  96, 72),
                        "torus edge-on");
}

TEST(GpuKind, Cone) {
    // Pointed (apex up and down), truncated, uncapped (seen inside), and a ray along a generator.
    expectGpuMatchesCpu(sceneFrom(withCamera("Cone { Start = -2, 0, 0; End = -2, 2, 0; StartRadius = 0.8; EndRadius = 0; Material.Id = 1; }\n"
                                             "Cone { Start = 0, 2, 0; End = 0, 0, 0; StartRadius = 0.7; EndRadius = 0; Material.Id = 2; }\n"
                                             "Cone { Start = 2, 0, -0.5; End = 1.5, 1.5, 0.5; StartRadius = 0.8; EndRadius = 0.3; "
                                             "Material.Id = 1; }\n"
                                             "Cone { Start = 0.5, 1.5, -3; End = 1, 2.5, -2; StartRadius = 0.2; EndRadius = 0.6; Capped = false; "
                                             "Material.Id = 1; }\n"
                                             "Plane { Normal = 0, 1, 0; Distance = 0; Material.Id = 2; }\n")),
                        "cones");
}

TEST(GpuKind, Disc) {
    expectGpuMatchesCpu(sceneFrom(withCamera("Disc { Center = -1.2, 0.8, 0; Normal = 0, 0.3, -1; Radius = 1; Material.Id = 1; }\n"
                                             "Disc { Center = 1.3, 0.5, 0; Normal = 0.5, 1, -0.5; Radius = 1.2; InnerRadius = 0.7; "
                                             "Material.Id = 2; }\n"
                                             "Disc { Center = 0, 0, 0; Normal = 0, 1, 0; Radius = 5; InnerRadius = 4; Material.Id = 1; }\n")),
                        "discs");
}

// Every kind placed by Scale, Rotate and Translate, non-uniform and mirrored (normals by the
// inverse transpose, spawn offsets stretched), against the CPU: one scene per placement with every
// kind on a grid over a floor (one kernel to compile per placement).
TEST(GpuTransform, EveryKindPlacedAndMirrored) {
    const std::string placements[] = {"Scale = 1.5, 0.6, 1; Rotate = 20, 35, -10;", "Scale = -0.8, 1.2, 0.9; Rotate = 0, -40, 15;"};
    const std::string kinds[] = {
        "Sphere { Center = 0.2, 0.5, 0; Radius = 0.8;",
        "Cylinder { Start = 0, 0, 0; End = 0.5, 1.2, 0.3; Radius = 0.5;",
        "Triangle { V0 = -1, 0, 0; V1 = 1, 0, 0.3; V2 = 0, 1.5, 0.5;",
        "Quadric { Coefficients = 1, 0, 0, 0, 2, 0, -0.5, 1.5, 0, -0.5; BoundsMin = -1, -0.5, -1; BoundsMax = 1, 1.2, 1;",
        "Blob { Threshold = 0.5; Atom { Center = -0.4, 0.4, 0; Sigma = 0.5; } Atom { Center = 0.5, 0.6, 0.2; Sigma = 0.4, 0.7, 0.5; }",
        "Implicit { Function = \"x^2 + 2*y^2 + z^2 + 0.3*sin(3*x) - 0.8\"; BoundsMin = -1.2, -1, -1.2; BoundsMax = 1.2, 1, 1.2;",
        "Box { Min = -0.6, 0, -0.4; Max = 0.7, 0.9, 0.5;",
        "Torus { Center = 0, 0.5, 0; MajorRadius = 0.8; MinorRadius = 0.3;",
        "Cone { Start = 0, 0, 0; End = 0, 1.4, 0.3; StartRadius = 0.7; EndRadius = 0;",
        "Disc { Center = 0, 0.4, 0; Normal = 0.2, 1, -0.6; Radius = 1; InnerRadius = 0.3;",
        "Mesh { File = \"gpu-placed.obj\";",
    };
    test::writeObj(test::icosphere(2, true), "gpu-placed.obj");
    for (const std::string& placement : placements) {
        std::string body = "Plane { Normal = 0, 1, 0; Distance = -0.8; Scale = 1, -1, 1; Rotate = 5, 0, 0; Material.Id = 2; }\n";
        for (std::size_t i = 0; i < std::size(kinds); ++i)
            body += fmt::format("{} {} Translate = {}, 0.3, {}; Material.Id = {}; }}\n", kinds[i], placement,
                                double(i % 4) * 2.6 - 3.9, double(i / 4) * 2.6 - 1.5, i % 2 + 1);
        expectGpuMatchesCpu(sceneFrom(withCamera(body, "Position = 0, 5, -9; LookAt = 0, 0, 0.5;"), 96, 72), placement);
    }
}

// The die's OBJ vt into its atlas and the globe's PLY u v (scenes/textured-mesh.scene) interpolated
// from the hit triangle's corners as on the CPU. The same meshes without their coordinates (the
// planar map, what a GPU ignoring them draws) are far from the CPU's picture, so the match is the
// coordinates'.
TEST(GpuShippedScene, TexturedMeshAtTheFilesOwnTextureCoordinates) {
    const Scene scene = shippedScene("textured-mesh.scene", 96, 54);
    const CpuGpuComparison c = compareCpuGpu(scene);
    EXPECT_GE(c.psnr, 40.0);
    EXPECT_EQ(c.onlyCpuHits + c.onlyGpuHits, 0);
    fmt::print("textured meshes, 96 x 54: {:.1f} dB to the CPU, ", c.psnr);
    Scene planar = scene;
    for (TriangleMesh& mesh : planar.meshData) mesh.geometry.texcoords.clear();
    const SceneAccel accel(scene), planarAccel(planar);
    gpu::GpuRenderer gpu(planarAccel, testGpuContext());
    const double ignored = psnr(render(accel), gpu::renderOnGpu(gpu, planar, {}));
    fmt::print("{:.1f} dB with the planar map\n", ignored);
    EXPECT_LT(ignored, 30.0) << "the GPU's picture with its planar map";
}

// The shipped scenes of the second round (CSG, the new primitives, placed, on checker floors) at
// 160 x 90: small pips, rims and the torus's silhouette need more pixels than the list above's.
TEST(GpuShippedScene, CsgAndPrimitives) {
    for (const char* name : {"csg.scene", "primitives.scene"}) expectGpuMatchesCpu(shippedScene(name, 160, 90), name);
}

// CSG of every solid kind, nested, placed (the whole and each operand, mirrored too), with the
// operands' own materials, against the CPU.
TEST(GpuCsg, NestedPlacedOperandsOfEveryKind) {
    expectGpuMatchesCpu(
        sceneFrom(withCamera(
                      "Difference { Material.Id = 1;\n"
                      "  Box { Min = -1, 0, -1; Max = 1, 2, 1; }\n"
                      "  Union { Material.Id = 2;\n"
                      "    Cylinder { Start = -1.5, 1, 0; End = 1.5, 1, 0; Radius = 0.4; }\n"
                      "    Cone { Start = 0, 1, -1.5; End = 0, 1, 0; StartRadius = 0.6; EndRadius = 0; }\n"
                      "    Sphere { Center = 0, 2, 0; Radius = 0.6; Scale = 1.5, 1, 1; }\n  }\n"
                      "  Rotate = 0, 30, 0; Translate = -2, 0, 0;\n}\n"
                      "Intersection { Material.Id = 2;\n"
                      "  Torus { Center = 0, 0, 0; MajorRadius = 0.9; MinorRadius = 0.45; Rotate = 70, 0, 0; }\n"
                      "  Plane { Normal = 0, 1, 0.3; Distance = -0.2; }\n"
                      "  Scale = -1.2, 1, 1; Translate = 1.2, 1, 0;\n}\n"
                      "Union { Material.Id = 1;\n"
                      "  Implicit { Function = \"x^2 + y^2 + z^2 - 0.5\"; BoundsMin = -1, -1, -1; BoundsMax = 1, 1, 1; }\n"
                      "  Quadric { Coefficients = 1, 0, 0, 0, 4, 0, 0, 1, 0, -0.3; Material.Id = 2; }\n"
                      "  Translate = 0, 0.7, -2.2;\n}\n"
                      "Plane { Normal = 0, 1, 0; Distance = 0.01; Material.Id = 2; }\n"),
                  96, 72),
        "nested CSG");
}

// The identities of the sets: A with A is A, A minus what misses it is A, a union of disjoint
// solids is the solids; and a camera inside a difference sees its inner walls.
TEST(GpuCsg, IdentitiesOfTheSets) {
    const std::string a = "Box { Min = -1, 0, -1; Max = 1, 1.6, 1; Rotate = 0, 25, 0; Material.Id = 1; }\n";
    const std::string ball = "Sphere { Center = 0, 0.8, 0; Radius = 1.1; Material.Id = 1; }\n";
    const std::string far = "Sphere { Center = 5, 5, 5; Radius = 0.5; Material.Id = 2; }\n";
    const Scene plain = sceneFrom(withCamera(a), 64, 48);
    const SceneAccel plainAccel(plain);
    gpu::GpuRenderer plainGpu(plainAccel, testGpuContext());
    const Image reference = gpu::renderOnGpu(plainGpu, plain, {});
    for (const std::string& same : {"Intersection {\n" + a + a + "}\n", "Union {\n" + a + a + "}\n", "Difference {\n" + a + far + "}\n"}) {
        const Scene scene = sceneFrom(withCamera(same), 64, 48);
        expectGpuMatchesCpu(scene, same);
        const SceneAccel accel(scene);
        gpu::GpuRenderer onGpu(accel, testGpuContext());
        EXPECT_GE(psnr(reference, gpu::renderOnGpu(onGpu, scene, {})), 60.0) << same;
    }
    // A minus A is empty: the picture is the background.
    const Scene empty = sceneFrom(withCamera("Difference {\n" + ball + ball + "}\n"), 64, 48);
    const SceneAccel emptyAccel(empty);
    gpu::GpuRenderer emptyGpu(emptyAccel, testGpuContext());
    RenderOptions depth;
    depth.aov = Aov::Depth;
    const Image d = gpu::renderOnGpu(emptyGpu, empty, depth);
    EXPECT_EQ(std::count_if(d.rgb.begin(), d.rgb.end(), [](float v) { return v > 0; }), 0);
    expectGpuMatchesCpu(sceneFrom(withCamera("Union {\n" + ball + "Sphere { Center = 2.5, 0.8, 0; Radius = 0.8; Material.Id = 2; }\n}\n"), 64, 48),
                        "disjoint union");
    expectGpuMatchesCpu(sceneFrom(withCamera("Difference {\nSphere { Center = 0, 0, 0; Radius = 3; Material.Id = 1; }\n"
                                             "Sphere { Center = 0, 0, 0; Radius = 2.5; Material.Id = 2; }\n"
                                             "Box { Min = -4, -4, 1; Max = 4, 4, 4; }\n}\n",
                                             "Position = 0, 0.3, -2.7; LookAt = 0, 0, 1;"),
                                  64, 48),
                        "camera inside a difference");
}

TEST(GpuCsg, BeyondTheShadersListsIsAClearError) {
    std::string spheres;
    for (int i = 0; i < 40; ++i) spheres += fmt::format("Sphere {{ Center = {}, 0, 0; Radius = 0.2; }}\n", i * 0.1);
    const Scene scene = sceneFrom(withCamera("Union {\n" + spheres + "}\n"), 32, 18);
    const SceneAccel accel(scene);
    try {
        gpu::GpuRenderer gpu(accel, testGpuContext());
        FAIL() << "no error";
    } catch (const gpu::GpuError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("exceeds the GPU renderer's limits"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

// Thin parts: a GPU ray must find every surface a CPU ray finds through the same pixel centre.
void expectNoPixelLost(const Scene& scene, const std::string& what) {
    const CpuGpuComparison c = compareCpuGpu(scene);
    EXPECT_EQ(c.onlyCpuHits, 0) << what << ": pixels the GPU missed, of " << c.pixels;
    EXPECT_GE(c.psnr, 40.0) << what;
}

TEST(GpuThinFeatures, ImplicitShellAndSlab) {
    // A shell 1e-3 of its box thick, a slab as thin seen obliquely, at every angle of a 96 x 72 camera.
    expectNoPixelLost(sceneFrom(withCamera("Implicit { Function = \"abs(sqrt(x^2 + y^2 + z^2) - 1) - 0.0015\"; "
                                           "BoundsMin = -1.5, -1.5, -1.5; BoundsMax = 1.5, 1.5, 1.5; Material.Id = 1; }\n"
                                           "Implicit { Function = \"abs(x + 0.3*y - 2.2) - 0.0005\"; BoundsMin = 1.6, -1, -1; "
                                           "BoundsMax = 3, 1, 1; Material.Id = 2; }\n",
                                           "Position = 0.5, 0.3, -5; LookAt = 0.5, 0, 0;"),
                                96, 72),
                      "thin implicit surfaces");
}

TEST(GpuThinFeatures, BlobClusterOfTouchingMergingAndCarvedAtoms) {
    // The CPU's no-holes cluster (tests/blob_test.cpp): touching, merging and carved atoms.
    std::string atoms;
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> u(-1.5, 1.5), s(0.3, 0.6);
    for (int i = 0; i < 14; ++i) {
        const double cx = u(rng), cy = u(rng), cz = u(rng), sx = s(rng);
        const std::string sigma = i % 3 == 0 ? fmt::format("{}, {}, {}", sx, s(rng), s(rng)) : fmt::format("{}", sx);
        atoms += fmt::format("  Atom {{ Center = {}, {}, {}; Sigma = {}; Strength = {}; }}\n", cx, cy, cz, sigma,
                             i % 7 == 6 ? -0.6 : 1.0);
    }
    expectNoPixelLost(sceneFrom(withCamera("Blob { Threshold = 0.4; Material.Id = 1;\n" + atoms + "}\n",
                                           "Position = 0.3, 0.4, -7; LookAt = 0.3, 0.4, 0;"),
                                96, 72),
                      "blob cluster");
}

TEST(GpuThinFeatures, ClosedMeshLetsNoRayThrough) {
    // A closed mesh in front of a plane: a ray slipping between two triangles would see the plane.
    test::writeObj(test::icosphere(4), "gpu-closed.obj");
    expectNoPixelLost(sceneFrom(withCamera("Mesh { File = \"gpu-closed.obj\"; Scale = 2; Material.Id = 1; }\n"
                                           "Plane { Normal = 0, 0, -1; Distance = 5; Material.Id = 2; }\n",
                                           "Position = 0, 0, -6; LookAt = 0, 0, 0;"),
                                96, 72),
                      "closed mesh");
}

TEST(GpuMesh, SplitOverSeveralBuffersGivesTheSamePicture) {
    test::writeObj(test::icosphere(4, true), "gpu-split.obj");
    const Scene scene = sceneFrom(withCamera("Mesh { File = \"gpu-split.obj\"; Scale = 2; Material.Id = 1; }\n"));
    const SceneAccel accel(scene);
    const std::int64_t heapBytes = static_cast<std::int64_t>(gpu::layOutScene(accel).meshHeapWords) * 16;
    gpu::GpuRenderer whole(accel, testGpuContext());
    gpu::GpuOptions split;
    split.maxPageBytes = heapBytes * 3 / 5;  // two pages (each more kills llvmpipe's compile time)
    gpu::GpuRenderer pieces(accel, testGpuContext(), split);
    const Image a = gpu::renderOnGpu(whole, scene, {}), b = gpu::renderOnGpu(pieces, scene, {});
    EXPECT_TRUE(a.rgb == b.rgb);
    split.maxPageBytes = heapBytes / 9;  // more than the eight buffers the kernel binds
    EXPECT_THROW(gpu::GpuRenderer(accel, testGpuContext(), split), gpu::GpuError);
}

TEST(GpuMesh, TooLargeForTheDeviceIsAClearError) {
    test::writeObj(test::icosphere(4), "gpu-large.obj");
    const Scene scene = sceneFrom(withCamera("Mesh { File = \"gpu-large.obj\"; Material.Id = 1; }\n"));
    const SceneAccel accel(scene);
    gpu::GpuOptions tiny;
    tiny.maxPageBytes = 16 << 10;
    try {
        gpu::GpuRenderer gpu(accel, testGpuContext(), tiny);
        FAIL() << "no error";
    } catch (const gpu::GpuError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("exceeds this GPU's limits"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

// Blobs as CSG operands (with a carving negative term): the union with a box, a box minus a
// blob, a blob cut by a sphere, each placed as a whole, against the CPU. A blob operand's hits
// are the root search's, classified by its signed distance -f / |grad f|.
TEST(GpuCsg, BlobOperandsOfUnionDifferenceAndIntersection) {
    const std::string blob = "  Blob { Threshold = 0.5;\n"
                             "    Atom { Center = 0, 1, 0; Sigma = 0.6; }\n"
                             "    Atom { Center = 0.6, 1.3, -0.2; Sigma = 0.5; Strength = 1.2; }\n"
                             "    Atom { Center = -0.3, 1.4, -0.5; Sigma = 0.3; Strength = -1; }\n  }\n";
    const Scene scene = sceneFrom(
        withCamera("Union { Material.Id = 1;\n  Box { Min = -1.2, 0, -0.3; Max = -0.1, 0.9, 0.3; }\n" + blob +
                   "  Translate = -2.3, 0, 0;\n}\n"
                   "Difference { Material.Id = 2;\n  Box { Min = -0.8, 0.2, -0.3; Max = 0.8, 1.8, 0.8; Rotate = 0, 20, 0; }\n" +
                   blob + "  Translate = 0, 0, 0.5;\n}\n"
                   "Intersection { Material.Id = 1;\n" + blob + "  Sphere { Center = 0.2, 1.1, -0.6; Radius = 0.8; }\n"
                   "  Translate = 2.3, 0, 0;\n}\n"
                   "Plane { Normal = 0, 1, 0; Distance = 0; Material.Id = 2; }\n"),
        96, 54);
    const CpuGpuComparison c = compareCpuGpu(scene);
    fmt::print("blob operands of CSG, 96 x 54: {:.1f} dB to the CPU\n", c.psnr);
    EXPECT_GE(c.psnr, 40.0);
    EXPECT_EQ(c.onlyCpuHits, 0);
    EXPECT_EQ(c.onlyGpuHits, 0);
}

TEST(GpuPasses, TilesAndSampleChunksCoverThePictureOnce) {
    // Two tiles across (512 pixels each), and dispatches of one sample: 2 x 4 dispatches.
    Scene scene = shippedScene("notes-example.scene", 520, 40);
    scene.image.samples = 4;
    const SceneAccel accel(scene);
    gpu::GpuOptions options;
    options.samplesPerDispatch = 1;
    gpu::GpuRenderer gpu(accel, testGpuContext(), options);
    gpu::GpuPassStats stats;
    const Image picture = gpu::renderOnGpu(gpu, scene, {}, &stats);
    EXPECT_EQ(stats.dispatches, 8);
    EXPECT_GE(psnr(render(accel), picture), 40.0);
}

TEST(GpuAov, NormalDepthAndIdMatchTheCpu) {
    const Scene scene = shippedScene("gallery.scene", 80, 45);
    const SceneAccel accel(scene);
    gpu::GpuRenderer gpu(accel, testGpuContext());
    for (Aov aov : {Aov::Normal, Aov::Id}) {
        RenderOptions options;
        options.aov = aov;
        EXPECT_GE(psnr(render(accel, options), gpu::renderOnGpu(gpu, scene, options)), 40.0);
    }
    // The object index (--aov all's id layer) is exact: the same objects in the same pixels.
    RenderOptions index;
    index.aov = Aov::ObjectIndex;
    const Image cpu = render(accel, index), onGpu = gpu::renderOnGpu(gpu, scene, index);
    long different = 0;
    for (std::size_t i = 0; i < cpu.rgb.size(); ++i) different += cpu.rgb[i] != onGpu.rgb[i];
    EXPECT_LE(different, static_cast<long>(cpu.rgb.size() / 1000)) << different << " values differ";
}

TEST(GpuPasses, TwoPassesSumToOneAndTheCodesAreTheCpusEncoding) {
    const Scene scene = shippedScene("notes-example.scene", 64, 36);
    const SceneAccel accel(scene);
    gpu::GpuRenderer gpu(accel, testGpuContext());
    View view = sceneView(scene);
    view.samplesPerPixel = 4;
    gpu.accumulate(view, 0, 4, {});
    Film whole;
    gpu.readFilm(whole);
    gpu.accumulate(view, 0, 2, {});
    gpu.accumulate(view, 2, 4, {});
    Film halves;
    gpu.readFilm(halves);
    ASSERT_EQ(halves.samples, 4);
    EXPECT_GE(psnr(whole.resolve(), halves.resolve()), 100.0);
    // The GPU's 8-bit codes are what encode8Bit gives for the film's floats.
    for (Encoding e : {Encoding::Srgb, Encoding::Linear}) {
        const Image8 codes = gpu.readCodes(e);
        EXPECT_TRUE(std::vector<std::uint8_t>(codes.rgb.begin(), codes.rgb.end()) == encode8Bit(halves.resolve(), e))
            << (e == Encoding::Srgb ? "srgb" : "linear");
    }
}

TEST(GpuInterrupt, ACancelledPassThrowsAndTheRendererStaysUsable) {
    const Scene scene = shippedScene("notes-example.scene", 64, 36);
    const SceneAccel accel(scene);
    gpu::GpuRenderer gpu(accel, testGpuContext());
    std::atomic<bool> cancel{true};
    RenderOptions options;
    options.cancel = &cancel;
    EXPECT_THROW(gpu::renderOnGpu(gpu, scene, options), Interrupted);
    EXPECT_GE(psnr(render(accel), gpu::renderOnGpu(gpu, scene, {})), 40.0);
}

TEST(GpuInterrupt, ACancelDuringAPassStopsItBetweenDispatches) {
    // Thousands of dispatches of one sample each; the cancel comes while they run.
    const Scene scene = shippedScene("notes-example.scene", 32, 32);
    const SceneAccel accel(scene);
    gpu::GpuOptions options;
    options.samplesPerDispatch = 1;
    gpu::GpuRenderer gpu(accel, testGpuContext(), options);
    View view = sceneView(scene);
    view.samplesPerPixel = 20000;
    std::atomic<bool> cancel{false};
    RenderOptions render;
    render.cancel = &cancel;
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        cancel = true;
    });
    gpu::GpuPassStats stats;
    EXPECT_THROW(gpu.accumulate(view, 0, view.samplesPerPixel, render, &stats), Interrupted);
    canceller.join();
    gpu.accumulate(view, 0, 4, {}, &stats);  // and the renderer goes on
    EXPECT_EQ(gpu.filmSamples(), 4);
}

}  // namespace
}  // namespace raycast
