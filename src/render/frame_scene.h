// The scene's acceleration structures and render backend as one frame of its animation sees
// them. A scene whose blobs follow molecular trajectories changes from frame to frame: the
// frame's model is put into the scene (showFrame, scene/animation.h) and the structures (the
// blobs' term BVHs, the scene's BVH) and the backend on them are built again; any other scene's
// are built once, for every frame. The render command and the viewer both render a frame through
// it, so that the viewer's frame k is the render command's.
#pragma once

#include <functional>
#include <memory>

#include "accel/scene_accel.h"
#include "render/chosen_backend.h"
#include "scene/scene.h"

namespace raycast {

class FrameScene {
public:
    using MakeBackend = std::function<ChosenBackend(const SceneAccel&)>;

    // Builds the structures of the model that `frame` shows. Keeps references to both
    // arguments: `scene` changes as other frames are asked for.
    FrameScene(Scene& scene, MakeBackend makeBackend, int frame = 0);

    // The backend that renders frame `frame`, valid until the next call; builds the structures
    // again when the frame shows another model than the last one asked for.
    const RenderBackend& backendFor(int frame);

    const SceneAccel& accel() const { return *accel_; }
    const ChosenBackend& chosen() const { return chosen_; }
    int rebuilds() const { return rebuilds_; }                  // builds after the first
    double rebuildSeconds() const { return rebuildSeconds_; }  // their time, summed

private:
    void build(int model);

    Scene& scene_;
    MakeBackend makeBackend_;
    std::unique_ptr<SceneAccel> accel_;
    ChosenBackend chosen_;  // after accel_: destroyed first, as it renders through it
    int model_ = -1;        // the trajectory model the structures hold
    int rebuilds_ = 0;
    double rebuildSeconds_ = 0;
};

}  // namespace raycast
