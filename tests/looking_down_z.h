// A camera at the origin looking down +z with a 60-degree field of view: the tile frustum tests'
// view, whose tiles' corner rays are easy to reason about.
#pragma once

#include "render/camera.h"

namespace raycast {

inline CameraSettings lookingDownZ() {
    CameraSettings s;
    s.position = {0, 0, 0};
    s.lookAt = {0, 0, 1};
    s.up = {0, 1, 0};
    s.fovY = 60;
    return s;
}

}  // namespace raycast
