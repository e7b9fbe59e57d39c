// An animation's frames as plain data (the Animation and Keyframe blocks) and the camera each
// frame looks through: keys interpolated linearly between the keyframes that set them, held
// before the first and after the last, then turned about the look-at point by the orbit.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/vec.h"

namespace raycast {

struct CameraSettings;
struct Scene;

// One key's value at a frame, as a Keyframe block sets it.
template <class T>
struct Keyed {
    int frame;
    T   value;
};

// The camera keys the Keyframe blocks set, each key's in order of frame (one per frame at most).
struct CameraKeys {
    std::vector<Keyed<Vec3>>   position, lookAt, up;
    std::vector<Keyed<double>> fovY;
};

struct AnimationSettings {
    int        frames = 1;  // numbered 0 .. frames - 1
    double     orbit  = 0;  // degrees the camera turns about the look-at point over the frames
    CameraKeys keys;
};

// The camera of frame `frame` (0 .. frames - 1) of the scene's animation.
CameraSettings cameraAtFrame(const Scene& scene, int frame);

// "" for a camera that gives a view, else what is wrong with it, naming the scene file's key
// (FieldOfView, LookAt or Up); `key` receives that key.
std::string cameraProblem(const CameraSettings& camera, std::string* key = nullptr);

// "" for a vertical field of view in degrees that gives a view (0 < fovY < 180), else the
// message, naming the scene file's key as `key` (FieldOfView, or a Keyframe's Camera.FieldOfView).
std::string fieldOfViewProblem(double fovY, std::string_view key);

}  // namespace raycast
