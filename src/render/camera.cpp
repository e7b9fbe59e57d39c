#include "render/camera.h"

#include <cmath>
#include <numbers>

namespace raycast {

Camera::Camera(const CameraSettings& s, int width, int height)
    : origin_(s.position), invWidth_(1.0 / width), invHeight_(1.0 / height), lensRadius_(0.5 * s.aperture),
      focalDistance_(s.focalDistance > 0 ? s.focalDistance : length(s.lookAt - s.position)) {
    const Vec3 look = normalize(s.lookAt - s.position);         // l
    const Vec3 right = normalize(cross(look, s.up));            // right = normalize(l x u)
    const Vec3 up = cross(right, look);                         // up = right x l
    const double theta = 0.5 * s.fovY * std::numbers::pi / 180.0;
    const double h = 2.0 * std::tan(theta);                     // h = 2 d tan(theta), d = 1
    const double w = h * width / height;                        // w = h W / H
    screenCentre_ = origin_ + look;
    horizontal_ = w * right;
    vertical_ = h * up;
    right_ = right;
    up_ = up;
}

}  // namespace raycast
