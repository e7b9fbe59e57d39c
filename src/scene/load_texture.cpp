#include "scene/load_texture.h"

#include <fstream>

#include "image/read_image.h"
#include "core/srgb_curve.h"

namespace raycast {

Texture loadTexture(const std::string& path) {
    const Image image = readImage(path);  // throws Error naming the file
    // readImage tells PFM (linear floats) from the 8-bit formats by the signature; so does this.
    char signature[2] = {};
    std::ifstream(path, std::ios::binary).read(signature, 2);
    const bool linear = signature[0] == 'P' && (signature[1] == 'F' || signature[1] == 'f');
    Texture texture{image.width, image.height, std::vector<float>(image.rgb.begin(), image.rgb.end())};
    if (!linear)
        for (float& value : texture.rgb) value = static_cast<float>(linearFromSrgb(value));
    return texture;
}

}  // namespace raycast
