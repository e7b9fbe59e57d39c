#include "scene/texture.h"

#include <cmath>

#include "scene/scene.h"

namespace raycast {

Colour sampleBilinear(const Texture& texture, double u, double v) {
    // In pixel units from the centre of the top-left pixel; floor and a positive remainder wrap
    // any coordinate, negative ones too.
    const double x = u * texture.width - 0.5, y = (1 - v) * texture.height - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double fx = x - x0, fy = y - y0;
    // In double, so that no coordinate, however far out, overflows an integer conversion.
    const auto wrap = [](double i, int n) {
        const double k = i - n * std::floor(i / n);
        return k >= 0 && k < n ? static_cast<int>(k) : 0;
    };
    const int c0 = wrap(x0, texture.width), c1 = wrap(x0 + 1, texture.width);
    const int r0 = wrap(y0, texture.height), r1 = wrap(y0 + 1, texture.height);
    const auto at = [&](int c, int r) {
        const float* p = &texture.rgb[(static_cast<std::size_t>(r) * texture.width + c) * 3];
        return Colour{p[0], p[1], p[2]};
    };
    return (1 - fy) * ((1 - fx) * at(c0, r0) + fx * at(c1, r0)) + fy * ((1 - fx) * at(c0, r1) + fx * at(c1, r1));
}

bool hasTexture(const Material& material) {
    return material.pattern != Material::Pattern::None || material.diffuseMap != Material::noMap;
}

Colour texturedDiffuse(const Material& material, const std::vector<Texture>& textures, const Vec3& local,
                       TextureCoordinates uv) {
    Colour diffuse = material.diffuse;
    if (material.pattern == Material::Pattern::Checker) {
        const double s = material.patternScale;
        const double cells = std::floor(local.x / s) + std::floor(local.y / s) + std::floor(local.z / s);
        if (std::fmod(cells, 2.0) != 0) diffuse = material.diffuse2;
    }
    if (material.diffuseMap != Material::noMap)
        diffuse = diffuse * sampleBilinear(textures[material.diffuseMap], uv.u / material.mapScale, uv.v / material.mapScale);
    return diffuse;
}

}  // namespace raycast
