// A scene from the project's scenes/ folder at a given size: small for a test, 1920x1080 for a
// benchmark (bench/render_loop.h includes this too).
#pragma once

#include <string>

#include "scene/load_scene.h"

namespace raycast {

inline Scene shippedScene(const std::string& name, int width, int height) {
    Scene scene = loadSceneFile(std::string(RAYCAST_SOURCE_DIR) + "/scenes/" + name);
    scene.image.width = width;
    scene.image.height = height;
    return scene;
}

}  // namespace raycast
