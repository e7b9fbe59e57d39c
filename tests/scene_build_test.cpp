#include "scene/build.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "error_text.h"
#include "scene/load_scene.h"
#include "core/suggest.h"

namespace raycast {
namespace {

Scene load(const std::string& text) { return loadSceneText(text, "t.scene"); }

std::string loadError(const std::string& text) { return errorText([&] { load(text); }); }

void expectVec(const Vec3& actual, const Vec3& expected) {
    EXPECT_DOUBLE_EQ(actual.x, expected.x);
    EXPECT_DOUBLE_EQ(actual.y, expected.y);
    EXPECT_DOUBLE_EQ(actual.z, expected.z);
}

// --- valid scenes --------------------------------------------------------------------------

TEST(SceneBuild, NotesExample) {
    Scene scene = load(
        "Light { Position = 0.0, 240.0, -100.0; Intensity = 1.0, 1.0, 1.0 ; }\n"
        "Material { Id = 0; Diffuse = 1.0, 1.0, 0.0; Reflection = 0.5; }\n"
        "Sphere { Center = 20.0, 20.0, 0.0; Radius = 9.0; Material.Id = 0; }\n");
    EXPECT_EQ(scene.file, "t.scene");
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].kind, Light::Kind::Point);
    expectVec(scene.lights[0].position, {0, 240, -100});
    expectVec(scene.lights[0].intensity, {1, 1, 1});
    ASSERT_EQ(scene.materials.size(), 2u);
    EXPECT_EQ(scene.materials[0].id, -1);  // the default material stays first
    EXPECT_EQ(scene.materials[1].id, 0);
    expectVec(scene.materials[1].diffuse, {1, 1, 0});
    EXPECT_EQ(scene.materials[1].reflection, 0.5);
    ASSERT_EQ(scene.spheres.size(), 1u);
    expectVec(scene.spheres[0].centre, {20, 20, 0});
    EXPECT_EQ(scene.spheres[0].radius, 9);
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].shape.kind, ShapeKind::Sphere);
    EXPECT_EQ(scene.objects[0].shape.index, 0u);
    EXPECT_EQ(scene.objects[0].material, 1u);
}

TEST(SceneBuild, EmptySceneHasDefaults) {
    Scene scene = load("");
    EXPECT_EQ(scene.image.width, 640);
    EXPECT_EQ(scene.image.height, 480);
    EXPECT_EQ(scene.image.samples, 1);
    EXPECT_EQ(scene.image.maxDepth, 5);
    expectVec(scene.image.background, {0, 0, 0});
    expectVec(scene.camera.position, {0, 0, 0});
    expectVec(scene.camera.lookAt, {0, 0, -1});
    expectVec(scene.camera.up, {0, 1, 0});
    EXPECT_EQ(scene.camera.fovY, 60);
    EXPECT_TRUE(scene.lights.empty());
    ASSERT_EQ(scene.materials.size(), 1u);
    expectVec(scene.materials[0].diffuse, {0.8, 0.8, 0.8});
    EXPECT_TRUE(scene.objects.empty());
}

TEST(SceneBuild, ImageAndCameraKeys) {
    Scene scene = load(
        "Image { Width = 320; Height = 200.0; Background = 0.1, 0.2, 0.3; Samples = 4; MaxDepth = 0; }\n"
        "Camera { Position = 0, 0, -10; LookAt = 0, 0, 0; Up = 0, 2, 0; FieldOfView = 45; }\n");
    EXPECT_EQ(scene.image.width, 320);
    EXPECT_EQ(scene.image.height, 200);
    expectVec(scene.image.background, {0.1, 0.2, 0.3});
    EXPECT_EQ(scene.image.samples, 4);
    EXPECT_EQ(scene.image.maxDepth, 0);
    expectVec(scene.camera.position, {0, 0, -10});
    expectVec(scene.camera.lookAt, {0, 0, 0});
    expectVec(scene.camera.up, {0, 2, 0});
    EXPECT_EQ(scene.camera.fovY, 45);
}

TEST(SceneBuild, CameraLookAtDefaultsToOneUnitDownMinusZFromPosition) {
    Scene scene = load("Camera { Position = 1, 2, 3; }");
    expectVec(scene.camera.lookAt, {1, 2, 2});
}

TEST(SceneBuild, MaterialDefaultsAndGreyShorthand) {
    Scene scene = load("Material { Id = 3; }\nMaterial { Id = 4; Ambient = 0.1; Specular = 0.5, 0.5, 0.5; Shininess = 0; }");
    ASSERT_EQ(scene.materials.size(), 3u);
    const Material& m = scene.materials[1];
    EXPECT_EQ(m.id, 3);
    expectVec(m.diffuse, {0.8, 0.8, 0.8});
    expectVec(m.ambient, {0, 0, 0});
    expectVec(m.specular, {0, 0, 0});
    EXPECT_EQ(m.shininess, 32);
    EXPECT_EQ(m.reflection, 0);
    expectVec(scene.materials[2].ambient, {0.1, 0.1, 0.1});
    expectVec(scene.materials[2].specular, {0.5, 0.5, 0.5});
    EXPECT_EQ(scene.materials[2].shininess, 0);
}

TEST(SceneBuild, CommentsDottedKeysNegativeAndExponentNumbers) {
    Scene scene = load(
        "# materials first\n"
        "Material { Id = 1; } // trailing comment\n"
        "Sphere {\n"
        "  Center = -1.5e1, .5, -2;  # hash comment\n"
        "  Radius = 2.5E-1;\n"
        "  Material.Id = 1;\n"
        "}\n");
    ASSERT_EQ(scene.spheres.size(), 1u);
    expectVec(scene.spheres[0].centre, {-15, 0.5, -2});
    EXPECT_DOUBLE_EQ(scene.spheres[0].radius, 0.25);
    EXPECT_EQ(scene.objects[0].material, 1u);
}

TEST(SceneBuild, ObjectWithoutMaterialGetsTheDefault) {
    Scene scene = load("Material { Id = 0; }\nSphere { Center = 0, 0, 0; Radius = 1; }");
    EXPECT_EQ(scene.objects[0].material, 0u);
}

TEST(SceneBuild, ForwardMaterialReferences) {
    Scene scene = load(
        "Sphere { Center = 0, 0, 0; Radius = 1; Material.Id = 7; }\n"
        "Triangle { V0 = 0, 0, 0; V1 = 1, 0, 0; V2 = 0, 1, 0; Material.Id = 2; }\n"
        "Material { Id = 2; }\n"
        "Material { Id = 7; Diffuse = 1, 0, 0; }\n");
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0].material, 2u);
    EXPECT_EQ(scene.materials[2].id, 7);
    EXPECT_EQ(scene.objects[1].material, 1u);
    EXPECT_EQ(scene.materials[1].id, 2);
}

TEST(SceneBuild, ObjectsInFileOrderWithIndicesPerKind) {
    Scene scene = load(
        "Sphere { Center = 0, 0, 0; Radius = 1; }\n"
        "Plane { Normal = 0, 1, 0; }\n"
        "Sphere { Center = 5, 0, 0; Radius = 2; }\n"
        "Cylinder { Start = 0, 0, 0; End = 0, 1, 0; Radius = 1; }\n"
        "Quadric { Coefficients = 1, 0, 0, 0, 1, 0, 0, 1, 0, -1; }\n"
        "Triangle { V0 = 0, 0, 0; V1 = 1, 0, 0; V2 = 0, 1, 0; }\n");
    ASSERT_EQ(scene.objects.size(), 6u);
    const ShapeKind kinds[] = {ShapeKind::Sphere, ShapeKind::Plane, ShapeKind::Sphere,
                               ShapeKind::Cylinder, ShapeKind::Quadric, ShapeKind::Triangle};
    const std::uint32_t indices[] = {0, 0, 1, 0, 0, 0};
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(scene.objects[i].shape.kind, kinds[i]) << i;
        EXPECT_EQ(scene.objects[i].shape.index, indices[i]) << i;
    }
    EXPECT_EQ(scene.spheres[1].radius, 2);
}

TEST(SceneBuild, PlaneIsNormalisedTogetherWithItsDistance) {
    Scene scene = load("Plane { Normal = 0, 3, 4; Distance = 10; }\nPlane { Normal = 0, 0, 2; }");
    ASSERT_EQ(scene.planes.size(), 2u);
    expectVec(scene.planes[0].normal, {0, 0.6, 0.8});
    EXPECT_DOUBLE_EQ(scene.planes[0].distance, 2);
    expectVec(scene.planes[1].normal, {0, 0, 1});
    EXPECT_EQ(scene.planes[1].distance, 0);  // Distance defaults to 0
}

TEST(SceneBuild, PlaneNormalisationSurvivesHugeAndTinyNormals) {
    Scene scene = load("Plane { Normal = 1e300, 0, 1e300; Distance = 1e300; }\nPlane { Normal = 0, 1e-320, 0; }");
    expectVec(scene.planes[0].normal, {std::sqrt(0.5), 0, std::sqrt(0.5)});
    EXPECT_DOUBLE_EQ(scene.planes[0].distance, std::sqrt(0.5));
    expectVec(scene.planes[1].normal, {0, 1, 0});
}

TEST(SceneBuild, Lights) {
    Scene scene = load("Light { Direction = 0, -2, 0; Intensity = 0.5; }\nLight { Position = 1, 2, 3; }");
    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_EQ(scene.lights[0].kind, Light::Kind::Directional);
    expectVec(scene.lights[0].direction, {0, -1, 0});
    expectVec(scene.lights[0].intensity, {0.5, 0.5, 0.5});
    EXPECT_EQ(scene.lights[1].kind, Light::Kind::Point);
    expectVec(scene.lights[1].intensity, {1, 1, 1});
}

TEST(SceneBuild, CylinderCappedDefaultsToTrue) {
    Scene scene = load(
        "Cylinder { Start = 0, 0, 0; End = 0, 2, 0; Radius = 0.5; }\n"
        "Cylinder { Start = 0, 0, 0; End = 0, 2, 0; Radius = 0.5; Capped = false; }\n");
    EXPECT_TRUE(scene.cylinders[0].capped);
    EXPECT_FALSE(scene.cylinders[1].capped);
    expectVec(scene.cylinders[0].end, {0, 2, 0});
    EXPECT_EQ(scene.cylinders[0].radius, 0.5);
}

TEST(SceneBuild, QuadricWithAndWithoutBounds) {
    Scene scene = load(
        "Quadric { Coefficients = 1, 2, 3, 4, 5, 6, 7, 8, 9, 10; }\n"
        "Quadric { Coefficients = 1, 0, 0, 0, 1, 0, 0, 0, 0, -1; BoundsMin = -1, -1, 0; BoundsMax = 1, 1, 0; }\n");
    const Quadric& q = scene.quadrics[0];
    EXPECT_EQ(q.a, 1);
    EXPECT_EQ(q.e, 5);
    EXPECT_EQ(q.j, 10);
    EXPECT_FALSE(q.clipped);
    EXPECT_TRUE(scene.quadrics[1].clipped);
    expectVec(scene.quadrics[1].box.lo, {-1, -1, 0});
    expectVec(scene.quadrics[1].box.hi, {1, 1, 0});
}

// --- errors, one per class -----------------------------------------------------------------

TEST(SceneBuild, SyntaxErrorsComeThroughLoad) {
    EXPECT_EQ(loadError("Sphere { Radius = 9.0 }"), "t.scene:1:23: error: expected ';' after value of 'Radius', found '}'");
}

TEST(SceneBuild, UnknownBlockType) {
    EXPECT_EQ(loadError("\n  Sphree { }"), "t.scene:2:3: error: unknown block type 'Sphree'; did you mean 'Sphere'?");
    EXPECT_EQ(loadError("camera { }"), "t.scene:1:1: error: unknown block type 'camera'; did you mean 'Camera'?");
    EXPECT_EQ(loadError("Teapot { }"),
              "t.scene:1:1: error: unknown block type 'Teapot' (known types: Image, Camera, Light, Material, Animation, "
              "Keyframe, Plane, Sphere, Cylinder, Triangle, Quadric, Mesh, Blob, Implicit, Box, Torus, Cone, Disc, Union, "
              "Intersection, Difference)");
}

TEST(SceneBuild, MeshFileNotFound) {  // Mesh blocks in full: tests/mesh_loader_test.cpp
    EXPECT_EQ(loadError("Mesh { File = \"a.obj\"; }"), "t.scene:1:15: error: mesh file 'a.obj' not found");
}

TEST(SceneBuild, UnknownKey) {
    EXPECT_EQ(loadError("Sphere {\n  Center = 0, 0, 0;\n  Radus = 1; }"),
              "t.scene:3:3: error: unknown key 'Radus' in Sphere; did you mean 'Radius'?");
    EXPECT_EQ(loadError("Sphere { Centre = 0, 0, 0; Radius = 1; }"),
              "t.scene:1:10: error: unknown key 'Centre' in Sphere; did you mean 'Center'?");
    EXPECT_EQ(loadError("Sphere { Material.ID = 1; }"),
              "t.scene:1:10: error: unknown key 'Material.ID' in Sphere; did you mean 'Material.Id'?");
    EXPECT_EQ(loadError("Sphere { Colour = 1; }"),
              "t.scene:1:10: error: unknown key 'Colour' in Sphere (known keys: Center, Radius, Material.Id, Scale, Rotate, "
              "Translate)");
}

TEST(SceneBuild, KeyGivenTwice) {
    EXPECT_EQ(loadError("Sphere {\n  Center = 0, 0, 0;\n    Radius = 1;\n  Radius = 2; }"),
              "t.scene:4:3: error: key 'Radius' given twice in Sphere (first at 3:5)");
}

TEST(SceneBuild, MissingRequiredKey) {
    EXPECT_EQ(loadError("\nSphere { Center = 0, 0, 0; }"), "t.scene:2:1: error: missing required key 'Radius' in Sphere");
    EXPECT_EQ(loadError("Material { Diffuse = 1; }"), "t.scene:1:1: error: missing required key 'Id' in Material");
    EXPECT_EQ(loadError("Plane { Distance = 1; }"), "t.scene:1:1: error: missing required key 'Normal' in Plane");
    EXPECT_EQ(loadError("Quadric { }"), "t.scene:1:1: error: missing required key 'Coefficients' in Quadric");
}

TEST(SceneBuild, WrongVectorLength) {
    EXPECT_EQ(loadError("Sphere { Center = 0, 0; Radius = 1; }"),
              "t.scene:1:19: error: 'Center' expects 3 numbers, found 2");
    EXPECT_EQ(loadError("Sphere { Center = 0; Radius = 1; }"), "t.scene:1:19: error: 'Center' expects 3 numbers, found 1");
    EXPECT_EQ(loadError("Sphere { Center = 0, 0, 0; Radius = 1, 2; }"),
              "t.scene:1:37: error: 'Radius' expects 1 number, found 2");
    EXPECT_EQ(loadError("Quadric { Coefficients = 1, 2, 3; }"),
              "t.scene:1:26: error: 'Coefficients' expects 10 numbers, found 3");
    EXPECT_EQ(loadError("Material { Id = 1; Diffuse = 1, 0; }"),
              "t.scene:1:30: error: 'Diffuse' expects 3 numbers (r, g, b) or 1 (grey), found 2");
}

TEST(SceneBuild, WrongValueType) {
    EXPECT_EQ(loadError("Sphere { Center = 0, 0, 0; Radius = big; }"),
              "t.scene:1:37: error: 'Radius' expects a number, found 'big'");
    EXPECT_EQ(loadError("Sphere { Center = 0, 0, 0; Radius = \"1\"; }"),
              "t.scene:1:37: error: 'Radius' expects a number, found \"1\"");
    EXPECT_EQ(loadError("Sphere { Center = 0, 0, 0; Radius = nan; }"),
              "t.scene:1:37: error: 'Radius' expects a number, found 'nan' (NaN and infinity are not allowed)");
    EXPECT_EQ(loadError("Sphere { Center = up; Radius = 1; }"), "t.scene:1:19: error: 'Center' expects 3 numbers, found 'up'");
    EXPECT_EQ(loadError("Material { Id = 1; Diffuse = \"red\"; }"),
              "t.scene:1:30: error: 'Diffuse' expects 3 numbers (r, g, b) or 1 (grey), found \"red\"");
    EXPECT_EQ(loadError("Image { Width = wide; }"), "t.scene:1:17: error: 'Width' expects an integer, found 'wide'");
    EXPECT_EQ(loadError("Sphere { Center = 0, 0, 0; Radius = -inf; }"),
              "t.scene:1:37: error: expected a digit after '-'");
}

TEST(SceneBuild, Booleans) {
    EXPECT_EQ(loadError("Cylinder { Start = 0, 0, 0; End = 0, 1, 0; Radius = 1; Capped = yes; }"),
              "t.scene:1:65: error: 'Capped' expects true or false, found 'yes'");
    EXPECT_EQ(loadError("Cylinder { Start = 0, 0, 0; End = 0, 1, 0; Radius = 1; Capped = 1; }"),
              "t.scene:1:65: error: 'Capped' expects true or false, found 1");
}

TEST(SceneBuild, Integers) {
    EXPECT_EQ(loadError("Image { Width = 640.5; }"), "t.scene:1:17: error: 'Width' expects an integer, found 640.5");
    EXPECT_EQ(loadError("Image { Samples = 1e10; }"),
              "t.scene:1:19: error: 'Samples' expects an integer from -2147483648 to 2147483647, found 10000000000");
    EXPECT_EQ(loadError("Sphere { Center = 0, 0, 0; Radius = 1; Material.Id = 1.5; }"),
              "t.scene:1:54: error: 'Material.Id' expects an integer, found 1.5");
}

TEST(SceneBuild, ImageRanges) {
    EXPECT_EQ(loadError("Image { Width = 0; }"), "t.scene:1:17: error: 'Width' must be positive, found 0");
    EXPECT_EQ(loadError("Image { Height = -480; }"), "t.scene:1:18: error: 'Height' must be positive, found -480");
    EXPECT_EQ(loadError("Image { Samples = 0; }"), "t.scene:1:19: error: 'Samples' must be positive, found 0");
    EXPECT_EQ(loadError("Image { MaxDepth = -1; }"), "t.scene:1:20: error: 'MaxDepth' must not be negative, found -1");
    EXPECT_EQ(loadError("Image { Background = -1; }"),
              "t.scene:1:22: error: 'Background' must not be negative, found -1, -1, -1");
}

TEST(SceneBuild, OnlyOneImageAndCamera) {
    EXPECT_EQ(loadError("Image { }\nImage { }"), "t.scene:2:1: error: only one Image block is allowed (the first is at 1:1)");
    EXPECT_EQ(loadError("Camera { }\n  Camera { }"),
              "t.scene:2:3: error: only one Camera block is allowed (the first is at 1:1)");
}

TEST(SceneBuild, CameraErrors) {
    EXPECT_EQ(loadError("Camera { Position = 1, 2, 3; LookAt = 1, 2, 3; }"),
              "t.scene:1:39: error: 'LookAt' must differ from 'Position'");
    EXPECT_EQ(loadError("Camera { Up = 0, 0, 0; }"), "t.scene:1:15: error: 'Up' must not be zero-length");
    EXPECT_EQ(loadError("Camera { LookAt = 0, 0, 5; Up = 0, 0, -2; }"),
              "t.scene:1:33: error: 'Up' must not be parallel to the view direction (from 'Position' to 'LookAt')");
    EXPECT_EQ(loadError("Camera { LookAt = 0, -5, 0; }"),
              "t.scene:1:1: error: the default 'Up' (0, 1, 0) is parallel to the view direction; give an 'Up'");
    EXPECT_EQ(loadError("Camera { FieldOfView = 180; }"),
              "t.scene:1:24: error: 'FieldOfView' must be greater than 0 and less than 180 degrees, found 180");
    EXPECT_EQ(loadError("Camera { FieldOfView = 0; }"),
              "t.scene:1:24: error: 'FieldOfView' must be greater than 0 and less than 180 degrees, found 0");
}

TEST(SceneBuild, LightErrors) {
    EXPECT_EQ(loadError("Light { Intensity = 1; }"),
              "t.scene:1:1: error: a Light needs 'Position' (point light) or 'Direction' (directional light)");
    EXPECT_EQ(loadError("Light { Position = 0, 0, 0; Direction = 0, -1, 0; }"),
              "t.scene:1:41: error: a Light takes 'Position' (point light) or 'Direction' (directional light), not both");
    EXPECT_EQ(loadError("Light { Direction = 0, 0, 0; }"), "t.scene:1:21: error: 'Direction' must not be zero-length");
    EXPECT_EQ(loadError("Light { Position = 0, 0, 0; Intensity = 1, -1, 1; }"),
              "t.scene:1:41: error: 'Intensity' must not be negative, found 1, -1, 1");
}

TEST(SceneBuild, MaterialErrors) {
    EXPECT_EQ(loadError("Material { Id = 1; }\nMaterial {\n  Id = 1; }"),
              "t.scene:3:8: error: material id 1 given twice (first at 1:17)");
    EXPECT_EQ(loadError("Material { Id = -1; }"), "t.scene:1:17: error: 'Id' must not be negative, found -1");
    EXPECT_EQ(loadError("Material { Id = 1; Reflection = 1.5; }"),
              "t.scene:1:33: error: 'Reflection' must be between 0 and 1, found 1.5");
    EXPECT_EQ(loadError("Material { Id = 1; Shininess = -2; }"),
              "t.scene:1:32: error: 'Shininess' must not be negative, found -2");
    EXPECT_EQ(loadError("Material { Id = 1; Diffuse = 1, -0.5, 1; }"),
              "t.scene:1:30: error: 'Diffuse' must not be negative, found 1, -0.5, 1");
}

TEST(SceneBuild, UnknownMaterialId) {
    EXPECT_EQ(loadError("Material { Id = 0; }\nMaterial { Id = 3; }\nSphere { Center = 0, 0, 0; Radius = 1; Material.Id = 7; }"),
              "t.scene:3:54: error: unknown material id 7 (known ids: 0, 3)");
    EXPECT_EQ(loadError("Plane { Normal = 0, 1, 0; Material.Id = 0; }"),
              "t.scene:1:41: error: unknown material id 0 (the scene has no Material blocks)");
    std::string many;
    for (int id = 0; id < 20; ++id) many += fmt::format("Material {{ Id = {}; }}\n", id * 10);
    EXPECT_EQ(loadError(many + "Plane { Normal = 0, 1, 0; Material.Id = 95; }"),
              "t.scene:21:41: error: unknown material id 95 (nearest known ids: 60, 70, 80, 90, 100, 110, 120, 130)");
}

TEST(SceneBuild, ShapeRanges) {
    EXPECT_EQ(loadError("Sphere { Center = 0, 0, 0; Radius = -1; }"), "t.scene:1:37: error: 'Radius' must be positive, found -1");
    EXPECT_EQ(loadError("Sphere { Center = 0, 0, 0; Radius = 0; }"), "t.scene:1:37: error: 'Radius' must be positive, found 0");
    EXPECT_EQ(loadError("Plane { Normal = 0, 0, 0; }"), "t.scene:1:18: error: 'Normal' must not be zero-length");
    EXPECT_EQ(loadError("Cylinder { Start = 1, 1, 1; End = 1, 1, 1; Radius = 1; }"),
              "t.scene:1:35: error: 'End' must differ from 'Start'");
    EXPECT_EQ(loadError("Cylinder { Start = 0, 0, 0; End = 1, 1, 1; Radius = 0; }"),
              "t.scene:1:53: error: 'Radius' must be positive, found 0");
}

TEST(SceneBuild, DegenerateTriangle) {
    EXPECT_EQ(loadError("Triangle { V0 = 0, 0, 0; V1 = 1, 1, 1; V2 = 0.3, 0.3, 0.3; }"),
              "t.scene:1:1: error: triangle has zero area ('V0', 'V1' and 'V2' lie on one line)");
    EXPECT_EQ(loadError("Triangle { V0 = 0, 0, 0; V1 = 0, 0, 0; V2 = 0, 1, 0; }"),
              "t.scene:1:1: error: triangle has zero area ('V0', 'V1' and 'V2' lie on one line)");
    // Tiny but well shaped triangles are fine: the test is relative to the edge lengths.
    EXPECT_NO_THROW(load("Triangle { V0 = 0, 0, 0; V1 = 1e-200, 0, 0; V2 = 0, 1e-200, 0; }"));
}

TEST(SceneBuild, QuadricErrors) {
    EXPECT_EQ(loadError("Quadric { Coefficients = 0, 0, 0, 0, 0, 0, 0, 0, 0, 0; }"),
              "t.scene:1:26: error: 'Coefficients' must not all be zero");
    EXPECT_EQ(loadError("Quadric { Coefficients = 1, 0, 0, 0, 1, 0, 0, 1, 0, -1; BoundsMax = 1, 1, 1; }"),
              "t.scene:1:69: error: 'BoundsMax' needs 'BoundsMin' too");
    EXPECT_EQ(loadError("Quadric { Coefficients = 1, 0, 0, 0, 1, 0, 0, 1, 0, -1; BoundsMin = 0, 2, 0; BoundsMax = 1, 1, 1; }"),
              "t.scene:1:69: error: 'BoundsMin' must not exceed 'BoundsMax' (y: 2 > 1)");
}

TEST(SceneBuild, NestedBlocksAreNotAllowedYet) {
    EXPECT_EQ(loadError("Sphere { Center = 0, 0, 0; Radius = 1;\n  Atom { } }"),
              "t.scene:2:3: error: block 'Sphere' cannot contain blocks");
}

TEST(SceneBuildSuggest, EditDistance) {
    EXPECT_EQ(editDistance("Radius", "Radius"), 0u);
    EXPECT_EQ(editDistance("Radus", "Radius"), 1u);
    EXPECT_EQ(editDistance("Sphree", "Sphere"), 1u);  // a swap of neighbours costs 1
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}

TEST(SceneBuildSuggest, OnlyCloseNamesAreSuggested) {
    const std::string_view keys[] = {"Id", "Diffuse", "Reflection"};
    EXPECT_EQ(nearestName("diffuse", keys), "Diffuse");  // case alone never blocks a suggestion
    EXPECT_EQ(nearestName("Reflexion", keys), "Reflection");
    EXPECT_EQ(nearestName("Refl", keys), "");          // 6 edits: too far
    EXPECT_EQ(nearestName("X", keys), "");             // replacing every letter is no suggestion
    EXPECT_EQ(didYouMean("Difuse", keys), "; did you mean 'Diffuse'?");
    EXPECT_EQ(didYouMean("Colour", keys), "");
}

TEST(SceneBuild, LoadSceneFileReadsAndNamesTheFile) {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / "raycast_scene_build_test";
    std::filesystem::create_directories(dir);
    std::string path = (dir / "ok.scene").string();
    std::ofstream(path) << "Sphere { Center = 0, 0, 0; Radius = 1; }\n";
    Scene scene = loadSceneFile(path);
    EXPECT_EQ(scene.file, path);
    EXPECT_EQ(scene.spheres.size(), 1u);

    std::string bad = (dir / "bad.scene").string();
    std::ofstream(bad) << "Sphere { Radius = 1; }\n";
    try {
        loadSceneFile(bad);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where().file, bad);
        EXPECT_EQ(e.where().line, 1);
        EXPECT_EQ(e.where().column, 1);
        EXPECT_EQ(e.message(), "missing required key 'Center' in Sphere");
    }
    std::filesystem::remove_all(dir);
}

TEST(SceneBuild, UnreadableFile) {
    try {
        loadSceneFile("/nonexistent/x.scene");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where().file, "/nonexistent/x.scene");
        EXPECT_EQ(e.where().line, 0);
        EXPECT_EQ(e.message(), "cannot open scene file '/nonexistent/x.scene': No such file or directory");
    }
    try {
        loadSceneFile(std::filesystem::temp_directory_path().string());
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), fmt::format("cannot open scene file '{}': Is a directory",
                                           std::filesystem::temp_directory_path().string()));
    }
}

}  // namespace
}  // namespace raycast
