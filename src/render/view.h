// What one render looks through: a camera and a picture size, and the size of the sample
// pattern its passes draw from. render() uses the scene's own camera and image; the viewer moves
// the camera and renders small previews while it moves.
#pragma once

#include "render/render_options.h"
#include "scene/scene.h"

namespace raycast {

struct View {
    CameraSettings camera;
    int width           = 0;  // pixels
    int height          = 0;
    int samplesPerPixel = 1;  // size of the stratified pattern (render/sampler.h) passes draw from
};

View sceneView(const Scene& scene);
// The scene's view as a render of `aov` takes it: one sample per pixel for an AOV.
View renderedView(const Scene& scene, Aov aov);

}  // namespace raycast
