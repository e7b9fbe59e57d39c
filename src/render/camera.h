// The notes' pinhole camera (docs/scene-format.md, "Camera"):
//   x[i,j] = o + d l + ((j + 0.5)/W - 0.5) w right + (0.5 - (i + 0.5)/H) h up,  v = normalize(x - o)
// with right = normalize(l x u), up = right x l, h = 2 d tan(theta), w = h W / H. The distance d
// cancels in v, so d = 1.
#pragma once

#include "accel/frustum.h"
#include "core/ray.h"
#include "scene/scene.h"

namespace raycast {

class Camera {
public:
    Camera(const CameraSettings& settings, int width, int height);

    // Ray through the image-plane point (px, py), in pixels from the top-left corner: the centre
    // of pixel row i, column j is (j + 0.5, i + 0.5).
    Ray rayThrough(double px, double py) const { return {origin_, normalize(planePoint(px, py) - origin_)}; }
    Ray pixelCentreRay(int row, int column) const { return rayThrough(column + 0.5, row + 0.5); }

    // The pyramid holding every ray through the image-plane rectangle [px0, px1] x [py0, py1].
    Frustum frustumThrough(double px0, double py0, double px1, double py1) const {
        const Vec3 corners[4] = {planePoint(px0, py0), planePoint(px1, py0), planePoint(px1, py1), planePoint(px0, py1)};
        return Frustum(origin_, corners, screenCentre_ - origin_);
    }

    // The formula's terms, for renderers that build the rays themselves (the GPU's).
    const Vec3& origin() const { return origin_; }           // o
    Vec3 look() const { return screenCentre_ - origin_; }    // d l, d = 1
    const Vec3& horizontal() const { return horizontal_; }   // w right
    const Vec3& vertical() const { return vertical_; }       // h up

private:
    Vec3 planePoint(double px, double py) const {  // x[i,j] of the formula above
        return screenCentre_ + (px * invWidth_ - 0.5) * horizontal_ + (0.5 - py * invHeight_) * vertical_;
    }

    Vec3 origin_;        // o
    Vec3 screenCentre_;  // o + d l
    Vec3 horizontal_;    // w right
    Vec3 vertical_;      // h up
    double invWidth_, invHeight_;
};

}  // namespace raycast
