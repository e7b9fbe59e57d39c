// The viewer's logic without a window: camera moves, controls, the refinement schedule and its
// film, replay files, file watching and hot reload. The window itself is tested under Xvfb
// (tests/view_cli_test.cpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <fmt/core.h>

#include "core/error.h"
#include "image/srgb.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "scene/load_scene.h"
#include "shipped_scene.h"
#include "viewer/bitmap_font.h"
#include "viewer/controls.h"
#include "viewer/timeline.h"
#include "viewer/event_replay.h"
#include "viewer/file_watch.h"
#include "viewer/frame_stats.h"
#include "viewer/live_scene.h"
#include "viewer/orbit_camera.h"
#include "viewer/progressive.h"
#include "viewer/srgb_decode.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;
constexpr double pi = std::numbers::pi;

void expectNear(const Vec3& a, const Vec3& b, double tol = 1e-9) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// The notes' example camera: 60 units in front of the sphere, along +z.
CameraSettings notesCamera() {
    CameraSettings c;
    c.position = {20, 20, -60};
    c.lookAt = {20, 20, 0};
    c.fovY = 30;
    return c;
}

// --- the film: passes add up to one render ------------------------------------------------

// The film sums in float, pass by pass: the same as one render but for rounding.
TEST(ViewerFilm, PassesOverSampleRangesAddUpToTheRender) {
    Scene scene = shippedScene("gallery.scene", 64, 36);
    scene.image.samples = 6;
    const SceneAccel accel(scene);
    const Image whole = render(accel);

    Film film(64, 36);
    const View view = sceneView(scene);
    for (auto [first, end] : {std::pair{0, 1}, {1, 3}, {3, 6}}) renderPass(accel, view, first, end, film);
    EXPECT_EQ(film.samples, 6);
    const Image passes = film.resolve();
    ASSERT_EQ(passes.rgb.size(), whole.rgb.size());
    for (std::size_t i = 0; i < whole.rgb.size(); ++i) ASSERT_NEAR(passes.rgb[i], whole.rgb[i], 1e-6 * (1 + whole.rgb[i])) << i;
}

TEST(ViewerFilm, EmptyFilmResolvesToBlack) {
    const Image image = Film(3, 2).resolve();
    EXPECT_EQ(image.width, 3);
    for (float v : image.rgb) EXPECT_EQ(v, 0.0f);
}

// --- camera moves ---------------------------------------------------------------------------

TEST(ViewerOrbit, YawTurnsTheEyeAboutUpAroundLookAt) {
    // Right-handed about +y: a quarter turn takes the offset (0, 0, -60) to (-60, 0, 0).
    const CameraSettings c = orbit(notesCamera(), pi / 2, 0);
    expectNear(c.position, {20 - 60, 20, 0});
    expectNear(c.lookAt, {20, 20, 0});
    expectNear(c.up, {0, 1, 0});
}

TEST(ViewerOrbit, DragRightTurnsTheSceneRightSoTheEyeGoesLeft) {
    // The notes' camera looks along +z with up +y, so its right is l x u = -x and its left +x.
    const CameraSettings c = orbitByDrag(notesCamera(), 180, 0);  // 180 px = 90 degrees
    expectNear(c.position, {20 + 60, 20, 0});
}

TEST(ViewerOrbit, DragDownRaisesTheEyeAndStopsShortOfThePole) {
    const CameraSettings up45 = orbitByDrag(notesCamera(), 0, 90);  // 45 degrees
    expectNear(up45.position, {20, 20 + 60 * std::sqrt(0.5), -60 * std::sqrt(0.5)});
    const CameraSettings top = orbitByDrag(notesCamera(), 0, 10000);
    const Vec3 offset = normalize(top.position - top.lookAt);
    EXPECT_NEAR(std::acos(offset.y) * 180 / pi, 1.0, 1e-9);  // one degree from straight above
    EXPECT_NEAR(length(top.position - top.lookAt), 60, 1e-9);
    // The picture stays defined: the look vector is not parallel to up.
    const Ray ray = Camera(top, 16, 9).pixelCentreRay(4, 8);
    EXPECT_TRUE(isFinite(ray.dir));
}

TEST(ViewerOrbit, PanDragMovesEyeAndLookAtSoTheLookAtPointFollowsTheMouse) {
    const CameraSettings c0 = notesCamera();
    const int height = 360;
    const CameraSettings c = panByDrag(c0, 10, -20, height);
    const double units = 2 * 60 * std::tan(15 * pi / 180) / height;
    // Mouse right by 10 px and up by 20 px: the camera moves left (+x) and down.
    expectNear(c.lookAt - c0.lookAt, {10 * units, -20 * units, 0});
    expectNear(c.position - c0.position, c.lookAt - c0.lookAt);
    EXPECT_NEAR(worldUnitsPerPixel(c0, height), units, 1e-15);
}

TEST(ViewerOrbit, WheelDollyScalesTheDistanceAndNeverReachesLookAt) {
    const CameraSettings in = dollyByWheel(notesCamera(), 2);
    expectNear(in.position, {20, 20, -60 * 0.81});
    const CameraSettings out = dollyByWheel(in, -2);
    expectNear(out.position, notesCamera().position);
    const CameraSettings close = dollyByWheel(notesCamera(), 1e6);
    EXPECT_GT(length(close.position - close.lookAt), 0);
}

TEST(ViewerOrbit, FlyMovesEyeAndLookAtAlongTheCameraAxesInLookDistances) {
    const CameraSettings c = fly(notesCamera(), 0.5, 0.25, -0.1);
    // forward +z, right -x, up +y; the distance to LookAt is 60.
    const Vec3 move{-0.25 * 60, -0.1 * 60, 0.5 * 60};
    expectNear(c.position, notesCamera().position + move);
    expectNear(c.lookAt, notesCamera().lookAt + move);
}

// --- controls -------------------------------------------------------------------------------

InputEvent motion(double dx, double dy) { return {InputEvent::Type::Motion, Button::Left, Key::Other, dx, dy}; }
InputEvent button(InputEvent::Type type, Button b) { return {type, b}; }
InputEvent key(InputEvent::Type type, Key k) { return {type, Button::Left, k}; }

TEST(ViewerControls, LeftDragOrbitsRightAndMiddleDragPanPlainMotionDoesNothing) {
    using Type = InputEvent::Type;
    Controls controls;
    CameraSettings camera = notesCamera();
    bool moved = false;
    controls.handle(motion(50, 0), camera, 360, moved);
    EXPECT_FALSE(moved);

    controls.handle(button(Type::ButtonDown, Button::Left), camera, 360, moved);
    controls.handle(motion(180, 0), camera, 360, moved);
    controls.handle(button(Type::ButtonUp, Button::Left), camera, 360, moved);
    EXPECT_TRUE(moved);
    expectNear(camera.position, orbitByDrag(notesCamera(), 180, 0).position);

    for (Button b : {Button::Right, Button::Middle}) {
        CameraSettings panned = notesCamera();
        controls.handle(button(Type::ButtonDown, b), panned, 360, moved);
        controls.handle(motion(10, 5), panned, 360, moved);
        controls.handle(button(Type::ButtonUp, b), panned, 360, moved);
        expectNear(panned.lookAt, panByDrag(notesCamera(), 10, 5, 360).lookAt);
    }
}

TEST(ViewerControls, KeysGiveCommandsAndWheelDollies) {
    using Type = InputEvent::Type;
    Controls controls;
    CameraSettings camera = notesCamera();
    bool moved = false;
    EXPECT_EQ(controls.handle(key(Type::KeyDown, Key::R), camera, 360, moved), Command::Reset);
    EXPECT_EQ(controls.handle(key(Type::KeyDown, Key::P), camera, 360, moved), Command::Screenshot);
    EXPECT_EQ(controls.handle(key(Type::KeyDown, Key::F12), camera, 360, moved), Command::Screenshot);
    EXPECT_EQ(controls.handle(key(Type::KeyDown, Key::H), camera, 360, moved), Command::ToggleHelp);
    EXPECT_EQ(controls.handle(key(Type::KeyDown, Key::Space), camera, 360, moved), Command::TogglePlay);
    EXPECT_EQ(controls.handle(key(Type::KeyDown, Key::Escape), camera, 360, moved), Command::Quit);
    EXPECT_EQ(controls.handle({Type::Quit}, camera, 360, moved), Command::Quit);
    EXPECT_EQ(controls.handle(key(Type::KeyUp, Key::Escape), camera, 360, moved), Command::None);
    EXPECT_FALSE(moved);
    controls.handle({Type::Wheel, Button::Left, Key::Other, 0, 1}, camera, 360, moved);
    EXPECT_TRUE(moved);
    expectNear(camera.position, dollyByWheel(notesCamera(), 1).position);
}

TEST(ViewerControls, HeldFlyKeysMoveTheCameraEachFrameUntilReleased) {
    using Type = InputEvent::Type;
    Controls controls;
    CameraSettings camera = notesCamera();
    bool moved = false;
    EXPECT_FALSE(controls.fly(0.1, camera));
    controls.handle(key(Type::KeyDown, Key::W), camera, 360, moved);
    controls.handle(key(Type::KeyDown, Key::E), camera, 360, moved);
    EXPECT_TRUE(controls.flying());
    EXPECT_TRUE(controls.fly(0.5, camera));  // W forward (+z), E up (+y)
    const double step = 0.5 * flyLookDistancesPerSecond * 60;
    expectNear(camera.position, notesCamera().position + Vec3{0, step, step});
    controls.handle(key(Type::KeyUp, Key::W), camera, 360, moved);
    controls.handle(key(Type::KeyUp, Key::E), camera, 360, moved);
    EXPECT_FALSE(controls.flying());
}

// Playback at 24 frames a second loops over the animation; the timeline's bar fills with the frame.
TEST(ViewerTimeline, PlaybackClockGivesTheFrameAndTheLineShowsIt) {
    EXPECT_EQ(frameAtPlayback(0, 120), 0);
    EXPECT_EQ(frameAtPlayback(1.0, 120), 24);
    EXPECT_EQ(frameAtPlayback(5.0, 120), 0);  // 120 frames are 5 s: it loops
    for (int frame : {0, 1, 23, 59, 119}) EXPECT_EQ(frameAtPlayback(playbackAtFrame(frame), 120), frame);
    EXPECT_EQ(timelineLine(0, 120, false), "frame   0/119 |#.............| Space: play");
    EXPECT_EQ(timelineLine(60, 120, true), "frame  60/119 |########......| Space: pause");
    EXPECT_EQ(timelineLine(119, 120, true), "frame 119/119 |##############| Space: pause");
    EXPECT_LE(timelineLine(999999, 1000000, true).size(), 50u);
}

TEST(ViewerControls, HelpListsEveryBinding) {
    std::string all;
    for (std::string_view line : controlsHelp) all += std::string(line) + "\n";
    for (const char* what : {"left drag", "right/middle drag", "wheel", "W A S D ", "Q E ", "R ", "P or F12", "H ", "Space", "Esc"})
        EXPECT_NE(all.find(what), std::string::npos) << what;
    for (std::string_view line : controlsHelp) EXPECT_LE(line.size(), 50u) << line;
}

// --- refinement schedule ----------------------------------------------------------------------

TEST(ViewerRefinement, StillPassesAccumulateToTheTargetThenStop) {
    Refinement r(16);
    Step s = r.next();  // cost unknown: one sample
    EXPECT_EQ(s.scale, 1);
    EXPECT_EQ(s.firstSample, 0);
    EXPECT_EQ(s.endSample, 1);
    r.finished(s, Refinement::stillBudget / 4);  // a sample costs a quarter of the pass budget
    s = r.next();
    EXPECT_EQ(s.firstSample, 1);
    EXPECT_EQ(s.endSample, 5);
    r.finished(s, Refinement::stillBudget);
    int passes = 2;
    while (!r.done()) {
        s = r.next();
        EXPECT_EQ(s.firstSample, r.samples());
        EXPECT_LE(s.endSample, 16);
        r.finished(s, Refinement::stillBudget);
        ++passes;
    }
    EXPECT_EQ(r.samples(), 16);
    EXPECT_EQ(passes, 5);  // 1, 4, 4, 4, 3
}

TEST(ViewerRefinement, MovingFramesPickTheScaleThatFitsTheBudget) {
    Refinement r(16);
    r.restart(true);
    Step s = r.next();  // unknown cost: a probe
    EXPECT_EQ(s.scale, Refinement::probeScale);
    // The probe took the whole budget at a quarter of each side: a full sample costs 16 budgets.
    r.finished(s, Refinement::movingBudget);
    EXPECT_EQ(r.samples(), 0);  // previews do not count
    r.restart(true);
    s = r.next();
    EXPECT_NEAR(s.scale, 4, 1e-12);
    EXPECT_FALSE(r.done());

    // A cheap scene: moving frames are full resolution and start the film.
    Refinement cheap(4);
    cheap.finished(cheap.next(), Refinement::movingBudget / 2);
    cheap.restart(true);
    s = cheap.next();
    EXPECT_EQ(s.scale, 1);
    EXPECT_EQ(s.endSample, 1);
    cheap.finished(s, Refinement::movingBudget / 2);
    EXPECT_EQ(cheap.samples(), 1);
}

TEST(ViewerRefinement, ANewTargetStartsTheFilmOver) {
    Refinement r(1);
    r.finished(r.next(), 0.001);
    ASSERT_TRUE(r.done());
    r.setTarget(1);
    EXPECT_TRUE(r.done());
    r.setTarget(8);
    EXPECT_FALSE(r.done());
    EXPECT_EQ(r.samples(), 0);
}

// --- replay files -----------------------------------------------------------------------------

TEST(ViewerReplay, ParsesEveryStep) {
    const auto steps = parseReplay(R"(# a comment
drag left 90 -30 3
  drag middle 1 2 1   # trailing comment
wheel -2
key w 5
key escape
frames 4
still
still 2.5
reload 2 10
screenshot out  dir/a.png
capture shown.png
stats orbit
quit
)", "r.txt");
    ASSERT_EQ(steps.size(), 13u);
    using Kind = ReplayStep::Kind;
    EXPECT_EQ(steps[0].kind, Kind::Drag);
    EXPECT_EQ(steps[0].line, 2);
    EXPECT_EQ(steps[0].button, Button::Left);
    EXPECT_EQ(steps[0].dx, 90);
    EXPECT_EQ(steps[0].dy, -30);
    EXPECT_EQ(steps[0].count, 3);
    EXPECT_EQ(steps[1].button, Button::Middle);
    EXPECT_EQ(steps[2].dy, -2);
    EXPECT_EQ(steps[3].key, Key::W);
    EXPECT_EQ(steps[3].count, 5);
    EXPECT_EQ(steps[4].key, Key::Escape);
    EXPECT_EQ(steps[5].count, 4);
    EXPECT_EQ(steps[6].timeout, 30);
    EXPECT_EQ(steps[7].timeout, 2.5);
    EXPECT_EQ(steps[8].count, 2);
    EXPECT_EQ(steps[8].timeout, 10);
    EXPECT_EQ(steps[9].kind, Kind::Screenshot);
    EXPECT_EQ(steps[9].text, "out dir/a.png");
    EXPECT_EQ(steps[10].kind, Kind::Capture);
    EXPECT_EQ(steps[11].text, "orbit");
    EXPECT_EQ(steps[12].kind, Kind::Quit);
}

TEST(ViewerReplay, MalformedStepsNameFileLineAndColumn) {
    const std::pair<const char*, const char*> cases[] = {
        {"frames 2\n  jump 3\n", "r.txt:2:3: error: unknown step 'jump'"},
        {"drag up 1 2 3\n", "r.txt:1:6: error: unknown button 'up'"},
        {"drag left 1 x 3\n", "r.txt:1:13: error: expected DY pixels, found 'x'"},
        {"drag left 1 2\n", "r.txt:1:14: error: expected FRAMES after '2'"},
        {"frames 0\n", "r.txt:1:8: error: a frame count must be a whole number >= 1"},
        {"key z\n", "r.txt:1:5: error: unknown key 'z'"},
        {"quit now\n", "r.txt:1:6: error: unexpected 'now' after the step"},
    };
    for (const auto& [text, message] : cases) {
        try {
            parseReplay(text, "r.txt");
            ADD_FAILURE() << text;
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
        }
    }
}

TEST(ViewerReplay, DragsPressMoveOnceAFrameAndRelease) {
    using Type = InputEvent::Type;
    ReplayPlayer player(parseReplay("drag right 30 -9 3\nscreenshot a.png\nquit\n", "r.txt"));
    ReplayState state;
    auto f = player.advance(state);
    ASSERT_EQ(f.events.size(), 2u);
    EXPECT_EQ(f.events[0].type, Type::ButtonDown);
    EXPECT_EQ(f.events[0].button, Button::Right);
    EXPECT_EQ(f.events[1].type, Type::Motion);
    EXPECT_EQ(f.events[1].dx, 10);
    EXPECT_EQ(f.events[1].dy, -3);
    f = player.advance(state);
    EXPECT_EQ(f.events.size(), 1u);
    f = player.advance(state);
    ASSERT_EQ(f.events.size(), 2u);
    EXPECT_EQ(f.events[1].type, Type::ButtonUp);
    f = player.advance(state);
    EXPECT_TRUE(f.events.empty());
    ASSERT_EQ(f.actions.size(), 2u);
    EXPECT_EQ(f.actions[0].text, "a.png");
    EXPECT_EQ(f.actions[1].kind, ReplayStep::Kind::Quit);
    EXPECT_TRUE(player.finished());
}

TEST(ViewerReplay, KeysAreHeldThroughTheirFramesAndReleasedOnTheNext) {
    using Type = InputEvent::Type;
    ReplayPlayer player(parseReplay("key d 2\n", "r.txt"));
    const ReplayState state;
    auto f = player.advance(state);
    ASSERT_EQ(f.events.size(), 1u);
    EXPECT_EQ(f.events[0].type, Type::KeyDown);
    EXPECT_TRUE(player.advance(state).events.empty());
    f = player.advance(state);
    ASSERT_EQ(f.events.size(), 1u);
    EXPECT_EQ(f.events[0].type, Type::KeyUp);
    EXPECT_TRUE(player.finished());
}

TEST(ViewerReplay, WaitsHoldUntilReachedAndTimeOut) {
    ReplayPlayer player(parseReplay("still\nreload 2 1\nstats done\n", "r.txt"));
    ReplayState state{0, false, 0};
    EXPECT_TRUE(player.advance(state).actions.empty());
    state.still = true;
    EXPECT_TRUE(player.advance(state).actions.empty());  // now waiting for the reloads
    EXPECT_TRUE(player.waitingForReload());
    state.reloads = 1;
    state.now = 0.5;
    auto f = player.advance(state);
    EXPECT_EQ(f.timedOut, nullptr);
    state.now = 2;
    f = player.advance(state);
    ASSERT_NE(f.timedOut, nullptr);
    EXPECT_EQ(f.timedOut->line, 2);

    ReplayPlayer reached(parseReplay("reload 2\nstats done\n", "r.txt"));
    f = reached.advance({0, false, 2});
    ASSERT_EQ(f.actions.size(), 1u);
    EXPECT_EQ(f.actions[0].text, "done");
}

// --- files ----------------------------------------------------------------------------------

class ViewerFiles : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(testing::TempDir()) / ("raycast-viewer-" + std::to_string(getpid()) + "-" +
                                               testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    // As editors save: a new file renamed over the old one, so no reader sees half of it.
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name) + ".tmp") << text;
        fs::rename(path(name) + ".tmp", path(name));
    }

    fs::path dir_;
};

TEST_F(ViewerFiles, WatchSeesEditsOfTheSameSizeRenamesDeletionAndReappearance) {
    write("a.scene", "one");
    FileWatch watch;
    watch.watch({path("a.scene"), path("missing.obj")});
    EXPECT_FALSE(watch.changed());
    // Saved at once, within one tick of the file clock, with the same size: the inode tells.
    write("a.scene", "two");
    EXPECT_TRUE(watch.changed());
    EXPECT_FALSE(watch.changed());
    fs::remove(path("a.scene"));
    EXPECT_TRUE(watch.changed());
    write("missing.obj", "now here");
    EXPECT_TRUE(watch.changed());
    EXPECT_FALSE(watch.changed());
}

const char* sceneText(const char* diffuse, const char* cameraZ = "-60") {
    static std::string text;
    text = std::string("Camera { Position = 20, 20, ") + cameraZ +
           "; LookAt = 20, 20, 0; FieldOfView = 30; }\n"
           "Light { Position = 0, 240, -100; }\n"
           "Material { Id = 0; Diffuse = " + diffuse + "; }\n"
           "Sphere { Center = 20, 20, 0; Radius = 9; Material.Id = 0; }\n";
    return text.c_str();
}

TEST_F(ViewerFiles, ReloadKeepsTheUsersCameraUnlessTheFilesCameraChanged) {
    write("s.scene", sceneText("1, 1, 0"));
    LiveScene live(path("s.scene"));
    ASSERT_TRUE(live.valid());
    EXPECT_EQ(live.files(), std::vector<std::string>{path("s.scene")});
    CameraSettings camera = orbit(live.fileCamera(), 0.3, 0.2);
    const CameraSettings user = camera;

    write("s.scene", sceneText("0, 1, 1"));
    EXPECT_EQ(live.reload(camera), LiveScene::Outcome::Loaded);
    EXPECT_EQ(live.scene().materials.back().diffuse, (Colour{0, 1, 1}));
    expectNear(camera.position, user.position, 0);

    write("s.scene", sceneText("0, 1, 1", "-80"));
    EXPECT_EQ(live.reload(camera), LiveScene::Outcome::CameraChanged);
    expectNear(camera.position, {20, 20, -80}, 0);
}

TEST_F(ViewerFiles, TheFilesWatchedAreTheSceneAndTheFilesItReads) {
    write("water.xyz", "3\nwater\nO 0 0 0\nH 0.7572 0.5865 0\nH -0.7572 0.5865 0\n");
    write("s.scene", "Blob { File = \"water.xyz\"; Threshold = 0.2; }\n");
    LiveScene live(path("s.scene"));
    ASSERT_TRUE(live.valid()) << live.error();
    const std::vector<std::string> files = live.files();
    ASSERT_EQ(files.size(), 2u);
    EXPECT_EQ(files[0], path("s.scene"));
    EXPECT_TRUE(fs::equivalent(files[1], path("water.xyz"))) << files[1];
    // A broken molecule is an error like any other, and the molecule stays watched for the fix.
    CameraSettings camera;
    write("water.xyz", "3\nwater\nO 0 0 0\n");
    EXPECT_EQ(live.reload(camera), LiveScene::Outcome::Failed);
    EXPECT_NE(live.error().find("water.xyz"), std::string::npos) << live.error();
    EXPECT_EQ(live.files(), files);
}

TEST_F(ViewerFiles, AnErrorKeepsTheLastGoodSceneAndSaysWhereItIs) {
    write("s.scene", sceneText("1, 1, 0"));
    LiveScene live(path("s.scene"));
    CameraSettings camera = live.fileCamera();
    write("s.scene", "Sphere {\n  Center = 0, 0, 0;\n  Radus = 1;\n}\n");
    EXPECT_EQ(live.reload(camera), LiveScene::Outcome::Failed);
    ASSERT_TRUE(live.valid());
    EXPECT_EQ(live.scene().spheres.size(), 1u);
    EXPECT_EQ(live.error().rfind(path("s.scene") + ":3:3: error:", 0), 0u) << live.error();
    // The camera of the good scene stays, and a fix clears the message.
    write("s.scene", sceneText("1, 0, 1"));
    EXPECT_EQ(live.reload(camera), LiveScene::Outcome::Loaded);
    EXPECT_TRUE(live.error().empty());
}

// A trajectory of three models: an oxygen passing a carbon at rest, from left to right.
std::string passingOxygen(int model) { return fmt::format("2\nmodel {}\nC 0 0 0\nO {} 0 -1\n", model + 1, 2 * model - 2); }

const char* blobScene(const char* file) {
    static std::string text;
    text = std::string("Image { Width = 48; Height = 32; Samples = 2; }\n"
                       "Camera { Position = 0, 0, -10; LookAt = 0, 0, 0; FieldOfView = 40; }\n"
                       "Light { Position = 10, 20, -10; }\n"
                       "Blob { File = \"") + file + "\"; Threshold = 0.2; Colour = ByElement; }\n";
    return text.c_str();
}

// Frame k shows model k through the render command's per-frame scene: the picture of frame 2 is
// that of a scene of model 3 alone, its structures built once for the frame (and handed to the
// GPU's callback) and not again while the frame stays.
TEST_F(ViewerFiles, AFrameOfATrajectoryShowsThatFramesModel) {
    write("path.xyz", passingOxygen(0) + passingOxygen(1) + passingOxygen(2));
    write("model3.xyz", passingOxygen(2));
    write("path.scene", blobScene("path.xyz"));
    write("model3.scene", blobScene("model3.xyz"));
    LiveScene live(path("path.scene"));
    ASSERT_TRUE(live.valid()) << live.error();
    EXPECT_EQ(live.scene().animation.frames, 3);
    int builds = 0;
    live.setOnBuild([&](const SceneAccel&) { ++builds; });
    const View view = sceneView(live.scene());
    const Image first = render(live.backendFor(0), view);
    EXPECT_EQ(builds, 0);  // frame 0's model is the one loaded
    const Image third = render(live.backendFor(2), view);
    EXPECT_EQ(builds, 1);
    EXPECT_EQ(render(live.backendFor(2), view).rgb, third.rgb);
    EXPECT_EQ(builds, 1);
    EXPECT_EQ(live.rebuilds(), 1);

    Scene alone = loadSceneFile(path("model3.scene"));
    const SceneAccel accel(alone);
    EXPECT_EQ(render(accel).rgb, third.rgb);
    EXPECT_NE(first.rgb, third.rgb);
    // A reload at frame 2 builds frame 2's model at once.
    CameraSettings camera = live.fileCamera();
    write("path.scene", std::string(blobScene("path.xyz")) + "// edited\n");
    EXPECT_EQ(live.reload(camera, 2), LiveScene::Outcome::Loaded);
    EXPECT_EQ(builds, 2);
    EXPECT_EQ(render(live.backendFor(2), view).rgb, third.rgb);
    EXPECT_EQ(builds, 2);
}

TEST_F(ViewerFiles, ASceneBrokenFromTheStartHasNoSceneButAnError) {
    write("s.scene", "Sphere { Radius = ; }\n");
    LiveScene live(path("s.scene"));
    EXPECT_FALSE(live.valid());
    EXPECT_NE(live.error().find(path("s.scene") + ":1:"), std::string::npos) << live.error();
}

// --- overlay font, window captures and statistics -------------------------------------------

TEST(ViewerCapture, ScreenCodesDecodeToValuesThatEncodeBackToThemselves) {
    for (int code = 0; code < 256; ++code)
        EXPECT_EQ(srgb8FromLinear(linearFromSrgb8(static_cast<std::uint8_t>(code))), code) << code;
}

TEST(ViewerFont, GlyphsAreLitWhereTheyShouldBe) {
    // 'I' is a vertical bar in the middle column; space is empty; unknown characters show '?'.
    for (int y = 1; y < 6; ++y) EXPECT_TRUE(glyphPixel('I', 2, y));
    EXPECT_FALSE(glyphPixel('I', 0, 3));
    for (int y = 0; y < glyphHeight; ++y)
        for (int x = 0; x < glyphWidth; ++x) {
            EXPECT_FALSE(glyphPixel(' ', x, y));
            EXPECT_EQ(glyphPixel('\x7f', x, y), glyphPixel('?', x, y));
        }
    EXPECT_FALSE(glyphPixel('A', 5, 0));
    EXPECT_FALSE(glyphPixel('A', -1, 0));
    // Every printable character but space lights something.
    for (char c = '!'; c <= '~'; ++c) {
        int lit = 0;
        for (int y = 0; y < glyphHeight; ++y)
            for (int x = 0; x < glyphWidth; ++x) lit += glyphPixel(c, x, y);
        EXPECT_GT(lit, 0) << c;
    }
}

TEST(ViewerStats, FramesPerSecondOverTheLastSecondAndOverAStretch) {
    FrameStats stats;
    for (int i = 0; i <= 40; ++i) stats.add({i * 0.025, 0.01, 100000});
    EXPECT_NEAR(stats.fps(), 40, 1e-9);
    EXPECT_NEAR(stats.mraysPerSecond(), 10, 1e-9);
    EXPECT_EQ(stats.stretch().frames, 41);
    stats.mark(1.0);
    for (int i = 1; i <= 10; ++i) stats.add({1.0 + i * 0.05, 0.02, 100000, i % 2 ? 1.0 : 0.5});
    EXPECT_EQ(stats.stretch().frames, 10);
    EXPECT_NEAR(stats.stretch().meanPixelShare(), 0.75, 1e-12);
    EXPECT_NEAR(stats.stretch().fps(), 20, 1e-9);
    EXPECT_NEAR(stats.stretch().mraysPerSecond(), 5, 1e-9);
}

}  // namespace
}  // namespace raycast
