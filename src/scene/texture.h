// Surface colour from a material's Pattern and DiffuseMap (docs/scene-format.md, "Material"): the
// checker in the object's own coordinates, and an image looked up bilinearly, repeating, at the
// surface's texture coordinates.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "geometry/shape.h"

namespace raycast {

struct Material;

// An image map's pixels as linear RGB (8-bit files sRGB-decoded when read), rows from the top.
struct Texture {
    int                width = 0, height = 0;
    std::vector<float> rgb;  // width * height * 3
};

// The image at (u, v), bilinear between the four nearest pixel centres, repeating in both
// directions (the pixel centre of column i is at u = (i + 0.5) / width; row 0 is the top, v = 1).
Colour sampleBilinear(const Texture& texture, double u, double v);

// Whether the material's diffuse colour varies over a surface (a Pattern or a DiffuseMap).
bool hasTexture(const Material& material);

// The diffuse colour of `material` at `local` (the object's own coordinates) with texture
// coordinates `uv`: Diffuse, or Diffuse2 on the checker's odd cells, times the DiffuseMap's
// colour at uv / MapScale.
Colour texturedDiffuse(const Material& material, const std::vector<Texture>& textures, const Vec3& local,
                       TextureCoordinates uv);

}  // namespace raycast
