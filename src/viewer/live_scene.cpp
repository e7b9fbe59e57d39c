#include "viewer/live_scene.h"

#include <fmt/core.h>

#include "core/error.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

bool sameCamera(const CameraSettings& a, const CameraSettings& b) {
    return a.position == b.position && a.lookAt == b.lookAt && a.up == b.up && a.fovY == b.fovY;
}

}  // namespace

LiveScene::LiveScene(std::string path) : path_(std::move(path)) {
    CameraSettings unused;
    reload(unused);
}

std::vector<std::string> LiveScene::files() const {
    std::vector<std::string> files = {path_};
    if (loaded_) files.insert(files.end(), loaded_->scene.inputs.begin(), loaded_->scene.inputs.end());
    return files;
}

LiveScene::Outcome LiveScene::reload(CameraSettings& camera, int frame) {
    std::unique_ptr<Loaded> next;
    const auto makeBackend = [this](const SceneAccel& accel) {
        if (onBuild_) onBuild_(accel);
        return cpuBackend(accel, scheduler_);
    };
    try {
        next = std::make_unique<Loaded>(loadSceneFile(path_), makeBackend, frame);
    } catch (const Error& e) {
        error_ = e.what();
        return Outcome::Failed;
    } catch (const std::exception& e) {  // whatever a loader throws, a bad edit must not end the viewer
        error_ = fmt::format("{}: error: {}", path_, e.what());
        return Outcome::Failed;
    }
    error_.clear();
    const bool cameraChanged = !loaded_ || !sameCamera(loaded_->scene.camera, next->scene.camera);
    loaded_ = std::move(next);
    if (!cameraChanged) return Outcome::Loaded;
    camera = loaded_->scene.camera;
    return Outcome::CameraChanged;
}

}  // namespace raycast
