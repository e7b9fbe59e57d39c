#include "render/film.h"

#include <algorithm>

namespace raycast {
namespace {

Image averaged(int width, int height, int samples, Image::Buffer sum) {
    Image image;
    image.width = width;
    image.height = height;
    image.rgb = std::move(sum);
    if (samples > 1) {
        const float scale = 1.0f / static_cast<float>(samples);
        for (float& v : image.rgb) v *= scale;
    } else if (samples == 0) {
        std::fill(image.rgb.begin(), image.rgb.end(), 0.0f);
    }
    return image;
}

}  // namespace

Image Film::resolve() const { return averaged(width, height, samples, sum); }

Image Film::release() && { return averaged(width, height, samples, std::move(sum)); }

}  // namespace raycast
