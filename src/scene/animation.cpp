#include "scene/animation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <fmt/core.h>

#include "scene/block_checks.h"
#include "scene/scene.h"

namespace raycast {
namespace {

// sin of the smallest angle between Up and the view direction that still gives a usable camera basis.
constexpr double minUpSine = 1e-6;

Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a + t * (b - a); }
double lerp(double a, double b, double t) { return a + t * (b - a); }

// The value of one camera key at `frame`: `given` where no keyframe sets it, else the keyframes'
// piecewise-linear curve, constant before the first and after the last.
template <class T>
T keyAt(const std::vector<Keyed<T>>& keys, int frame, const T& given) {
    if (keys.empty()) return given;
    const auto after = std::lower_bound(keys.begin(), keys.end(), frame,
                                        [](const Keyed<T>& k, int f) { return k.frame < f; });
    if (after == keys.end()) return keys.back().value;
    if (after->frame == frame || after == keys.begin()) return after->value;
    const Keyed<T>& before = *std::prev(after);
    const double t = static_cast<double>(frame - before.frame) / (after->frame - before.frame);
    return lerp(before.value, after->value, t);
}

// v turned by `degrees` about the unit axis, right-handed (Rodrigues' rotation formula).
Vec3 rotate(const Vec3& v, const Vec3& axis, double degrees) {
    const double a = degrees * std::numbers::pi / 180, c = std::cos(a), s = std::sin(a);
    return c * v + s * cross(axis, v) + (1 - c) * dot(axis, v) * axis;
}

}  // namespace

CameraSettings cameraAtFrame(const Scene& scene, int frame) {
    const AnimationSettings& animation = scene.animation;
    const CameraKeys& keys = animation.keys;
    CameraSettings camera = scene.camera;
    camera.position = keyAt(keys.position, frame, camera.position);
    camera.lookAt = keyAt(keys.lookAt, frame, camera.lookAt);
    camera.up = keyAt(keys.up, frame, camera.up);
    camera.fovY = keyAt(keys.fovY, frame, camera.fovY);
    if (animation.orbit != 0 && frame != 0)
        if (const auto axis = unitVector(camera.up))
            camera.position = camera.lookAt + rotate(camera.position - camera.lookAt, axis->unit,
                                                     animation.orbit * frame / animation.frames);
    return camera;
}

std::string fieldOfViewProblem(double fovY, std::string_view key) {
    if (fovY > 0 && fovY < 180) return {};
    return fmt::format("'{}' must be greater than 0 and less than 180 degrees, found {}", key, fovY);
}

std::string cameraProblem(const CameraSettings& camera, std::string* key) {
    const auto fail = [&](const char* name, std::string message) {
        if (key) *key = name;
        return message;
    };
    if (std::string problem = fieldOfViewProblem(camera.fovY, "FieldOfView"); !problem.empty())
        return fail("FieldOfView", std::move(problem));
    const auto view = unitVector(camera.lookAt - camera.position);
    if (!view) return fail("LookAt", "'LookAt' must differ from 'Position'");
    const auto up = unitVector(camera.up);
    if (!up) return fail("Up", "'Up' must not be zero-length");
    if (length(cross(view->unit, up->unit)) < minUpSine)
        return fail("Up", "'Up' must not be parallel to the view direction (from 'Position' to 'LookAt')");
    return {};
}

}  // namespace raycast
