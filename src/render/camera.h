// The notes' pinhole camera (docs/scene-format.md, "Camera"):
//   x[i,j] = o + d l + ((j + 0.5)/W - 0.5) w right + (0.5 - (i + 0.5)/H) h up,  v = normalize(x - o)
// with right = normalize(l x u), up = right x l, h = 2 d tan(theta), w = h W / H. The distance d
// cancels in v, so d = 1.
//
// With an aperture the camera is a thin lens (docs/scene-format.md, "Depth of field"; pbrt-v4
// 5.2.3): a sample's ray starts at a point a of the lens disc (diameter Aperture, in the plane of
// right and up around o) and passes through the point where the pinhole ray of the same image
// sample meets the plane at FocalDistance along l, so that plane is in focus.
#pragma once

#include <cmath>

#include "accel/frustum.h"
#include "core/ray.h"
#include "render/sampler.h"
#include "scene/scene.h"

namespace raycast {

class Camera {
public:
    Camera(const CameraSettings& settings, int width, int height);

    // Ray through the image-plane point (px, py), in pixels from the top-left corner: the centre
    // of pixel row i, column j is (j + 0.5, i + 0.5).
    Ray rayThrough(double px, double py) const { return {origin_, unit(planePoint(px, py) - origin_)}; }
    Ray pixelCentreRay(int row, int column) const { return rayThrough(column + 0.5, row + 0.5); }
    // rayThrough(px[i], py[i]) into rays[i] for i < n (at most 8), four at a time in lanes of
    // double (AVX2), bit for bit: the packets' primary rays, whose square roots and divisions
    // alone took half the tile loop's time one by one (docs/speed.md, "The notes-style render,
    // tenth session"). Pinhole rays: the lens is not used.
    void raysThrough(const double* px, const double* py, int n, Ray* rays) const;

    // Whether the camera is a thin lens rather than a pinhole: its rays do not all start at o.
    bool hasLens() const { return lensRadius_ > 0; }
    // The ray through (px, py) from the lens point `lens` (of the unit disc, scaled to the lens):
    // from a = o + lensRadius (lens.x right + lens.y up) towards f = o + FocalDistance (x - o),
    // where x - o has length 1 along l. Without a lens, rayThrough(px, py).
    Ray rayThrough(double px, double py, DiscPoint lens) const {
        if (!hasLens()) return rayThrough(px, py);
        const Vec3 focus = origin_ + focalDistance_ * (planePoint(px, py) - origin_);
        const Vec3 start = origin_ + lensRadius_ * (lens.x * right_ + lens.y * up_);
        return {start, normalize(focus - start)};
    }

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
    Vec3 lensRight() const { return lensRadius_ * right_; }  // the lens's radius along right
    Vec3 lensUp() const { return lensRadius_ * up_; }        // and along up
    double focalDistance() const { return focalDistance_; }

private:
    // normalize(d) (core/vec.h) with its dot product's products fused as the compiler fuses
    // them there, written out so that raysThrough's lanes can round as this does.
    static Vec3 unit(const Vec3& d) { return d * (1.0 / std::sqrt(std::fma(d.z, d.z, std::fma(d.x, d.x, d.y * d.y)))); }
    // x[i,j] of the formula above. Its products are fused with the sums as written, so that
    // raysThrough's lanes (camera.cpp) round as this does whatever the compiler would contract.
    Vec3 planePoint(double px, double py) const {
        const double a = std::fma(px, invWidth_, -0.5), b = std::fma(-py, invHeight_, 0.5);
        return {std::fma(b, vertical_.x, std::fma(a, horizontal_.x, screenCentre_.x)),
                std::fma(b, vertical_.y, std::fma(a, horizontal_.y, screenCentre_.y)),
                std::fma(b, vertical_.z, std::fma(a, horizontal_.z, screenCentre_.z))};
    }

    Vec3 origin_;        // o
    Vec3 screenCentre_;  // o + d l
    Vec3 horizontal_;    // w right
    Vec3 vertical_;      // h up
    Vec3 right_, up_;    // unit vectors of the lens plane
    double invWidth_, invHeight_;
    double lensRadius_;     // Aperture / 2
    double focalDistance_;  // FocalDistance, |LookAt - Position| by default
};

}  // namespace raycast
