// The scene the viewer shows, reloaded when its files change: the last good scene stays until a
// new one loads without error, and the user's camera stays unless the file's camera changed.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "accel/scene_accel.h"
#include "render/cpu_renderer.h"
#include "render/tbb_tile_scheduler.h"
#include "scene/scene.h"

namespace raycast {

class LiveScene {
public:
    // Loads `path`; a scene error does not throw but is kept in error(), for the window to show.
    explicit LiveScene(std::string path);

    enum class Outcome {
        Loaded,         // a new scene; the camera is the user's still
        CameraChanged,  // a new scene whose Camera block differs: `camera` is set to it
        Failed,         // error() says why; the last good scene stays
    };
    // Reads the files again. `camera` is the user's.
    Outcome reload(CameraSettings& camera);

    bool valid() const { return loaded_ != nullptr; }  // a good scene has loaded at some point
    const Scene& scene() const { return loaded_->scene; }
    const SceneAccel& accel() const { return loaded_->accel; }
    const RenderBackend& backend() const { return loaded_->backend; }  // renders the scene
    const std::string& error() const { return error_; }  // `file:line:column: error: ...`; empty if none
    const CameraSettings& fileCamera() const { return loaded_->scene.camera; }

    // The files the scene is read from, to watch for changes: the scene file and the files its
    // blocks read (Scene::inputs: molecules, meshes), those of the last good scene after an error.
    std::vector<std::string> files() const;

private:
    // The accel refers to the scene and the backend to both: they live in one heap block that
    // never moves, built when the scene loads.
    struct Loaded {
        Scene scene;
        SceneAccel accel;
        CpuRenderer backend;
        Loaded(Scene s, TileScheduler& scheduler) : scene(std::move(s)), accel(scene), backend(accel, scheduler) {}
    };

    TbbTileScheduler scheduler_;
    std::string path_;
    std::unique_ptr<Loaded> loaded_;
    std::string error_;
};

}  // namespace raycast
