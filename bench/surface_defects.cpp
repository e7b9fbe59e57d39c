// Counts back-facing first hits and isolated dark pixels, and checks the dark ones by brute
// force (tests/surface_defects.h), in pictures the raycast command wrote, for the full-size
// figures of docs/implicit-surfaces.md:
//   raycast render S.scene --spp 1 -o c.pfm
//   raycast render S.scene --aov normal -o n.pfm
//   raycast render S.scene --aov depth -o d.pfm
//   raycast_surface_defects S.scene c.pfm n.pfm d.pfm
#include <cstdio>

#include "image/read_image.h"
#include "scene/load_scene.h"
#include "surface_defects.h"

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: %s SCENE COLOUR.pfm NORMAL.pfm DEPTH.pfm\n", argv[0]);
        return 2;
    }
    try {
        const raycast::Scene scene = raycast::loadSceneFile(argv[1]);
        const raycast::Image colour = raycast::readImage(argv[2]), normal = raycast::readImage(argv[3]),
                             depth = raycast::readImage(argv[4]);
        if (colour.width != depth.width || normal.width != depth.width || colour.height != depth.height ||
            normal.height != depth.height) {
            std::fprintf(stderr, "the three pictures differ in size\n");
            return 1;
        }
        const raycast::SceneAccel accel(scene);
        const raycast::SurfaceDefects d = raycast::findSurfaceDefects(scene, accel, colour, normal, depth);
        std::printf("%dx%d: %lld hits, %lld back-facing first hits, %lld isolated dark pixels (%lld shaded otherwise "
                    "than a brute-force march says)\n",
                    depth.width, depth.height, static_cast<long long>(d.hits), static_cast<long long>(d.backFacing),
                    static_cast<long long>(d.isolatedDark), static_cast<long long>(d.unexplainedDark));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
