#include "render/frame_scene.h"

#include <chrono>

#include "scene/animation.h"

namespace raycast {

FrameScene::FrameScene(Scene& scene, MakeBackend makeBackend, int frame)
    : scene_(scene), makeBackend_(std::move(makeBackend)) {
    build(trajectoryModel(scene_, frame));
}

void FrameScene::build(int model) {
    chosen_ = {};
    accel_.reset();
    showFrame(scene_, model);
    accel_ = std::make_unique<SceneAccel>(scene_);
    chosen_ = makeBackend_(*accel_);
    model_ = model;
}

const RenderBackend& FrameScene::backendFor(int frame) {
    if (const int model = trajectoryModel(scene_, frame); model != model_) {
        const auto start = std::chrono::steady_clock::now();
        build(model);
        rebuildSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ++rebuilds_;
    }
    return *chosen_.backend;
}

}  // namespace raycast
