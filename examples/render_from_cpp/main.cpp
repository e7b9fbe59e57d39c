// Renders a scene from C++ with the installed raycast library:
//   render_from_cpp SCENE OUT.png
#include <cstdio>

#include <raycast/raycast.h>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s SCENE OUT.png\n", argv[0]);
        return 2;
    }
    try {
        raycast::Scene scene = raycast::loadSceneFile(argv[1]);
        scene.image.width = 64;  // settings are plain data: change them before rendering
        scene.image.height = 48;
        const raycast::SceneAccel accel(scene);
        const raycast::Image image = raycast::render(accel);
        raycast::writeImage(image, argv[2]);
    } catch (const raycast::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
