// The scene the viewer shows, reloaded when its files change: the last good scene stays until a
// new one loads without error, and the user's camera stays unless the file's camera changed. A
// frame of its animation is shown through the per-frame scene the render command renders
// through (render/frame_scene.h): a molecular trajectory's frame k shows model k.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "accel/scene_accel.h"
#include "render/frame_scene.h"
#include "render/tbb_tile_scheduler.h"
#include "scene/scene.h"

namespace raycast {

class LiveScene {
public:
    // Loads `path` at frame 0; a scene error does not throw but is kept in error(), for the window
    // to show.
    explicit LiveScene(std::string path);

    // `onBuild` is called from now on with the structures of each scene loaded and of each frame
    // of another model, before anything renders them (the viewer's GPU takes its buffers from them).
    using OnBuild = std::function<void(const SceneAccel&)>;
    void setOnBuild(OnBuild onBuild) { onBuild_ = std::move(onBuild); }

    enum class Outcome {
        Loaded,         // a new scene; the camera is the user's still
        CameraChanged,  // a new scene whose Camera block differs: `camera` is set to it
        Failed,         // error() says why; the last good scene stays
    };
    // Reads the files again and builds the structures of `frame`. `camera` is the user's.
    Outcome reload(CameraSettings& camera, int frame = 0);

    bool valid() const { return loaded_ != nullptr; }  // a good scene has loaded at some point
    const Scene& scene() const { return loaded_->scene; }
    // The structures of the frame last asked for (the first model of a trajectory until then).
    const SceneAccel& accel() const { return loaded_->frames.accel(); }
    // The CPU renderer of frame `frame`, valid until the next call: a frame of another model of a
    // trajectory than the last one asked for builds the structures again (and calls OnBuild).
    const RenderBackend& backendFor(int frame) { return loaded_->frames.backendFor(frame); }
    int rebuilds() const { return loaded_->frames.rebuilds(); }  // of the scene loaded last
    const std::string& error() const { return error_; }  // `file:line:column: error: ...`; empty if none
    const CameraSettings& fileCamera() const { return loaded_->scene.camera; }

    // The files the scene is read from, to watch for changes: the scene file and the files its
    // blocks read (Scene::inputs: molecules, meshes), those of the last good scene after an error.
    std::vector<std::string> files() const;

private:
    // The frame's structures refer to the scene, which they change (the trajectory's model): both
    // live in one heap block that never moves, built when the scene loads.
    struct Loaded {
        Scene scene;
        FrameScene frames;
        Loaded(Scene s, FrameScene::MakeBackend makeBackend, int frame)
            : scene(std::move(s)), frames(scene, std::move(makeBackend), frame) {}
    };

    TbbTileScheduler scheduler_;
    std::string path_;
    OnBuild onBuild_;
    std::unique_ptr<Loaded> loaded_;
    std::string error_;
};

}  // namespace raycast
