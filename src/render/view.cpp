#include "render/view.h"

namespace raycast {

View sceneView(const Scene& scene) {
    return {scene.camera, scene.image.width, scene.image.height, scene.image.samples};
}

View renderedView(const Scene& scene, Aov aov) {
    View view = sceneView(scene);
    if (aov != Aov::Colour) view.samplesPerPixel = 1;
    return view;
}

}  // namespace raycast
