// The Animation and Keyframe blocks: each frame's camera (keys interpolated between keyframes,
// held outside them, turned by the orbit), the blocks' errors, and output patterns.
#include <gtest/gtest.h>

#include <cmath>

#include "app/frame_pattern.h"
#include "error_text.h"
#include "scene/animation.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

Scene load(const std::string& text) { return loadSceneText(text, "t.scene"); }
std::string loadError(const std::string& text) { return errorText([&] { load(text); }); }

void expectNear(const Vec3& actual, const Vec3& expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-12);
    EXPECT_NEAR(actual.y, expected.y, 1e-12);
    EXPECT_NEAR(actual.z, expected.z, 1e-12);
}

TEST(Animation, WithoutBlocksEveryFrameIsTheCamera) {
    const Scene scene = load("Camera { Position = 1, 2, 3; LookAt = 0, 0, 0; FieldOfView = 40; }");
    EXPECT_EQ(scene.animation.frames, 1);
    const CameraSettings camera = cameraAtFrame(scene, 0);
    EXPECT_EQ(camera.position, (Vec3{1, 2, 3}));
    EXPECT_EQ(camera.fovY, 40);
}

TEST(Animation, KeysAreLinearBetweenKeyframesAndHeldOutside) {
    const Scene scene = load(
        "Camera { Position = 0, 0, -10; LookAt = 0, 0, 0; FieldOfView = 60; }\n"
        "Animation { Frames = 12; }\n"
        "Keyframe { Frame = 8; Camera.Position = 0, 4, -20; Camera.FieldOfView = 20; }\n"
        "Keyframe { Frame = 2; Camera.Position = 0, 0, -10; Camera.FieldOfView = 50; }\n"
        "Keyframe { Frame = 4; Camera.LookAt = 1, 0, 0; }\n");
    EXPECT_EQ(scene.animation.frames, 12);
    // Before the first keyframe of a key it holds that keyframe's value.
    EXPECT_EQ(cameraAtFrame(scene, 0).position, (Vec3{0, 0, -10}));
    EXPECT_EQ(cameraAtFrame(scene, 0).fovY, 50);
    EXPECT_EQ(cameraAtFrame(scene, 0).lookAt, (Vec3{1, 0, 0}));
    // Between 2 and 8: a quarter of the way at 3.5 would be frame 3.5; frame 5 is half way.
    expectNear(cameraAtFrame(scene, 5).position, {0, 2, -15});
    EXPECT_DOUBLE_EQ(cameraAtFrame(scene, 5).fovY, 35);
    expectNear(cameraAtFrame(scene, 3).position, {0, 2.0 / 3, -10 - 10.0 / 6});
    // At and after the last it holds; keys no keyframe sets are the Camera block's.
    EXPECT_EQ(cameraAtFrame(scene, 8).position, (Vec3{0, 4, -20}));
    EXPECT_EQ(cameraAtFrame(scene, 11).position, (Vec3{0, 4, -20}));
    EXPECT_EQ(cameraAtFrame(scene, 11).up, (Vec3{0, 1, 0}));
}

TEST(Animation, OrbitTurnsThePositionAboutTheLookAtAlongUp) {
    const Scene scene = load(
        "Camera { Position = 2, 1, -10; LookAt = 2, 1, 0; Up = 0, 2, 0; }\n"
        "Animation { Frames = 4; Orbit = 360; }\n");
    expectNear(cameraAtFrame(scene, 0).position, {2, 1, -10});
    // 90 degrees right-handed about +y takes -z to -x; the distance to LookAt and Up stay.
    expectNear(cameraAtFrame(scene, 1).position, {-8, 1, 0});
    expectNear(cameraAtFrame(scene, 2).position, {2, 1, 10});
    expectNear(cameraAtFrame(scene, 3).position, {12, 1, 0});
    EXPECT_EQ(cameraAtFrame(scene, 3).lookAt, (Vec3{2, 1, 0}));
}

TEST(Animation, BlockErrorsNameTheirPlace) {
    EXPECT_EQ(loadError("Animation { Frames = 0; }"),
              "t.scene:1:22: error: 'Frames' must be positive, found 0");
    EXPECT_EQ(loadError("Animation { Frames = 2; }\nAnimation { Frames = 3; }"),
              "t.scene:2:1: error: only one Animation block is allowed (the first is at 1:1)");
    EXPECT_EQ(loadError("Animation { Frames = 10; }\nKeyframe { Frame = 10; Camera.FieldOfView = 30; }"),
              "t.scene:2:20: error: keyframe for frame 10, but the animation has 10 frames (0 to 9)");
    EXPECT_EQ(loadError("Animation { Frames = 10; }\nKeyframe { Frame = 3; Camera.FieldOfView = 30; }\n"
                        "Keyframe { Frame = 3; Camera.FieldOfView = 40; }"),
              "t.scene:3:20: error: a second Keyframe for frame 3 (the first is at 2:20)");
    EXPECT_EQ(loadError("Animation { Frames = 10; }\nKeyframe { Frame = 3; }"),
              "t.scene:2:1: error: a Keyframe sets at least one of Camera.Position, Camera.LookAt, Camera.Up, "
              "Camera.FieldOfView");
    EXPECT_EQ(loadError("Animation { Frames = 10; }\nKeyframe { Frame = 3; Camera.FieldOfView = 180; }"),
              "t.scene:2:44: error: 'Camera.FieldOfView' must be greater than 0 and less than 180 degrees, found 180");
    EXPECT_EQ(loadError("Keyframe { Frame = 0; Camera.Positon = 1, 2, 3; }"),
              "t.scene:1:23: error: unknown key 'Camera.Positon' in Keyframe; did you mean 'Camera.Position'?");
}

// The position passes through LookAt half way: that frame has no view direction.
TEST(Animation, AFrameWithoutAViewIsAnError) {
    EXPECT_EQ(loadError("Camera { LookAt = 0, 0, 0; Position = 0, 0, -1; }\nAnimation { Frames = 5; }\n"
                        "Keyframe { Frame = 0; Camera.Position = 0, 0, -1; }\n"
                        "Keyframe { Frame = 4; Camera.Position = 0, 0, 1; }"),
              "t.scene:4:20: error: the camera of frame 2 is not valid: 'LookAt' must differ from 'Position'");
}

TEST(FramePattern, PutsTheFrameNumberWhereTheConversionIs) {
    EXPECT_FALSE(FramePattern::parse("out.png"));
    EXPECT_EQ(FramePattern::parse("frames/shot-%04d.png")->path(7), "frames/shot-0007.png");
    EXPECT_EQ(FramePattern::parse("frames/shot-%04d.png")->path(12345), "frames/shot-12345.png");
    EXPECT_EQ(FramePattern::parse("f%d.png")->path(42), "f42.png");
    EXPECT_EQ(FramePattern::parse("f%3d.png")->path(5), "f  5.png");
    EXPECT_EQ(FramePattern::parse("100%%-%d.png")->path(3), "100%-3.png");
    EXPECT_EQ(errorText([] { FramePattern::parse("f%s.png"); }),
              "error: output pattern 'f%s.png': a '%' must start one integer conversion such as %d or %04d (write %% "
              "for a %)");
    EXPECT_EQ(errorText([] { FramePattern::parse("%d-%d.png"); }),
              "error: output pattern '%d-%d.png' has more than one integer conversion: one takes the frame number");
}

}  // namespace
}  // namespace raycast
