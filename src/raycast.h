// raycast as a library: load a scene, render it, write the picture.
//
//   #include <raycast/raycast.h>
//   raycast::Scene scene = raycast::loadSceneFile("scene.txt");
//   raycast::SceneAccel accel(scene);
//   raycast::Image image = raycast::render(accel);
//   raycast::writeImage(image, "out.png");
//
// Every failure throws raycast::Error, whose what() reads `file:line:column: error: ...`.
#pragma once

#include "accel/scene_accel.h"
#include "core/error.h"
#include "image/image.h"
#include "image/write_image.h"
#include "render/render_aov_layers.h"
#include "render/renderer.h"
#include "scene/load_scene.h"
#include "scene/scene.h"
