#include "viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace raycast {
namespace {

// Rodrigues' rotation of v by `angle` radians about the unit axis k.
Vec3 rotate(const Vec3& v, const Vec3& k, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + cross(k, v) * s + k * (dot(k, v) * (1 - c));
}

struct Axes {
    Vec3 look, right, up;  // the camera's own frame, as render/camera.h builds it
};

Axes axes(const CameraSettings& camera) {
    const Vec3 look = normalize(camera.lookAt - camera.position);
    const Vec3 right = normalize(cross(look, camera.up));
    return {look, right, cross(right, look)};
}

constexpr double poleMargin = std::numbers::pi / 180;  // one degree

}  // namespace

CameraSettings orbit(const CameraSettings& camera, double yaw, double pitch) {
    const Vec3 up = normalize(camera.up);
    Vec3 offset = rotate(camera.position - camera.lookAt, up, yaw);
    // The polar angle between the offset and up; raising the eye by `pitch` lowers it.
    const double polar = std::acos(std::clamp(dot(normalize(offset), up), -1.0, 1.0));
    pitch = std::clamp(pitch, polar - (std::numbers::pi - poleMargin), polar - poleMargin);
    // Rotating about offset x up moves the offset towards up for a positive angle. A file camera
    // looking along up has no such axis (nor a picture: render/camera.h needs l x u); leave it.
    const Vec3 axis = cross(offset, up);
    if (lengthSquared(axis) > 0) offset = rotate(offset, normalize(axis), pitch);
    CameraSettings result = camera;
    result.position = camera.lookAt + offset;
    return result;
}

CameraSettings orbitByDrag(const CameraSettings& camera, double dx, double dy) {
    return orbit(camera, -dx * orbitRadiansPerPixel, dy * orbitRadiansPerPixel);
}

CameraSettings pan(const CameraSettings& camera, double right, double up) {
    const Axes a = axes(camera);
    const Vec3 move = a.right * right + a.up * up;
    CameraSettings result = camera;
    result.position += move;
    result.lookAt += move;
    return result;
}

CameraSettings panByDrag(const CameraSettings& camera, double dx, double dy, int height) {
    // The scene follows the mouse, so the camera moves the other way; y grows downwards.
    const double units = worldUnitsPerPixel(camera, height);
    return pan(camera, -dx * units, dy * units);
}

CameraSettings dolly(const CameraSettings& camera, double factor) {
    CameraSettings result = camera;
    result.position = camera.lookAt + (camera.position - camera.lookAt) * std::max(factor, 1e-6);
    return result;
}

CameraSettings dollyByWheel(const CameraSettings& camera, double notches) {
    return dolly(camera, std::pow(dollyFactorPerNotch, notches));
}

CameraSettings fly(const CameraSettings& camera, double forward, double right, double up) {
    const Axes a = axes(camera);
    const double distance = length(camera.lookAt - camera.position);
    const Vec3 move = (a.look * forward + a.right * right + a.up * up) * distance;
    CameraSettings result = camera;
    result.position += move;
    result.lookAt += move;
    return result;
}

double worldUnitsPerPixel(const CameraSettings& camera, int height) {
    // The image plane at the LookAt distance d is 2 d tan(theta) tall (docs/scene-format.md, "Camera").
    const double distance = length(camera.lookAt - camera.position);
    return 2 * distance * std::tan(0.5 * camera.fovY * std::numbers::pi / 180) / height;
}

}  // namespace raycast
