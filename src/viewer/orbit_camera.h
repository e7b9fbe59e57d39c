// Camera moves of a modelling tool, as plain functions on the scene's CameraSettings, so the
// maths is tested without a window. Every move keeps `up` as the file gave it (the world's up):
// orbiting turns about it, so the horizon stays level.
#pragma once

#include <numbers>

#include "scene/scene.h"

namespace raycast {

// Mouse-to-camera rates, fixed so that scripted input gives a known camera (tests/viewer_test.cpp).
inline constexpr double orbitRadiansPerPixel = std::numbers::pi / 360;  // half a degree per pixel
inline constexpr double dollyFactorPerNotch  = 0.9;  // one wheel notch away from the user: 10% closer
inline constexpr double flyLookDistancesPerSecond = 1.0;  // fly speed, in distances to LookAt

// Turns the eye about the LookAt point: `yaw` radians about `up` (right-handed), then `pitch`
// radians about the camera's right axis, positive raising the eye. The pitch is clamped one
// degree short of the poles, where the look vector would be parallel to `up`.
CameraSettings orbit(const CameraSettings& camera, double yaw, double pitch);

// A mouse drag of (dx, dy) pixels (y down) orbits as if grabbing the scene: dragging right
// turns it right (the eye goes left), dragging down tilts its top towards the viewer.
CameraSettings orbitByDrag(const CameraSettings& camera, double dx, double dy);

// Moves eye and LookAt together by `right` and `up` world units along the camera's own axes.
CameraSettings pan(const CameraSettings& camera, double right, double up);

// A drag of (dx, dy) pixels in a window `height` pixels tall pans so that the LookAt point
// follows the mouse.
CameraSettings panByDrag(const CameraSettings& camera, double dx, double dy, int height);

// Scales the eye's distance to LookAt by `factor` (< 1 moves closer); the eye never reaches it.
CameraSettings dolly(const CameraSettings& camera, double factor);

// Wheel notches (positive: away from the user) dolly by dollyFactorPerNotch each.
CameraSettings dollyByWheel(const CameraSettings& camera, double notches);

// Moves eye and LookAt together by `forward`, `right` and `up` distances to LookAt along the
// camera's axes (W S, D A, E Q held for a time).
CameraSettings fly(const CameraSettings& camera, double forward, double right, double up);

// World units one pixel spans at the LookAt distance in an image `height` pixels tall.
double worldUnitsPerPixel(const CameraSettings& camera, int height);

}  // namespace raycast
