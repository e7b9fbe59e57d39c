#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <immintrin.h>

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

// planePoint and unit for four lanes: the same fused and plain operations in the same order,
// each lane rounded as the scalar instruction rounds (IEEE), so each ray is rayThrough's.
void Camera::raysThrough(const double* px, const double* py, int n, Ray* rays) const {
    const __m256d invWidth = _mm256_set1_pd(invWidth_), invHeight = _mm256_set1_pd(invHeight_);
    const __m256d minusHalf = _mm256_set1_pd(-0.5), half = _mm256_set1_pd(0.5), one = _mm256_set1_pd(1.0);
    for (int first = 0; first < n; first += 4) {
        const int count = std::min(4, n - first);
        // Lanes past n repeat the last point. The vectors are made from the points' doubles,
        // not loaded from just stored arrays, whose narrow stores a wide load must wait for.
        const auto lanes = [&](const double* p) {
            const int last = first + count - 1;
            return _mm256_set_pd(p[std::min(first + 3, last)], p[std::min(first + 2, last)], p[std::min(first + 1, last)],
                                 p[first]);
        };
        const __m256d a = _mm256_fmadd_pd(lanes(px), invWidth, minusHalf);
        const __m256d b = _mm256_fnmadd_pd(lanes(py), invHeight, half);  // -(y h) + 0.5, as fma(-y, h, 0.5)
        const auto towards = [&](double centre, double horizontal, double vertical, double origin) {
            const __m256d p = _mm256_fmadd_pd(b, _mm256_set1_pd(vertical),
                                              _mm256_fmadd_pd(a, _mm256_set1_pd(horizontal), _mm256_set1_pd(centre)));
            return _mm256_sub_pd(p, _mm256_set1_pd(origin));
        };
        const __m256d dx = towards(screenCentre_.x, horizontal_.x, vertical_.x, origin_.x);
        const __m256d dy = towards(screenCentre_.y, horizontal_.y, vertical_.y, origin_.y);
        const __m256d dz = towards(screenCentre_.z, horizontal_.z, vertical_.z, origin_.z);
        const __m256d squared = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dx, dx, _mm256_mul_pd(dy, dy)));
        const __m256d inverse = _mm256_div_pd(one, _mm256_sqrt_pd(squared));
        alignas(32) double vx[4], vy[4], vz[4];
        _mm256_store_pd(vx, _mm256_mul_pd(dx, inverse));
        _mm256_store_pd(vy, _mm256_mul_pd(dy, inverse));
        _mm256_store_pd(vz, _mm256_mul_pd(dz, inverse));
        for (int j = 0; j < count; ++j) rays[first + j] = {origin_, {vx[j], vy[j], vz[j]}};
    }
}

}  // namespace raycast
