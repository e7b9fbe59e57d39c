#include "scene/load_texture.h"

#include "core/srgb_curve.h"
#include "image/read_image.h"

namespace raycast {

Texture loadTexture(const std::string& path) {
    const DecodedImage decoded = readImageFile(path);  // throws Error naming the file
    const Image& image = decoded.image;
    Texture texture{image.width, image.height, std::vector<float>(image.rgb.begin(), image.rgb.end())};
    // Codes of 8- and 16-bit files are sRGB-encoded; float files hold linear values already.
    if (!decoded.linear)
        for (float& value : texture.rgb) value = static_cast<float>(linearFromSrgb(value));
    return texture;
}

}  // namespace raycast
