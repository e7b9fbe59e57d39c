// Reading a material's DiffuseMap image (scene/texture.h) with the project's image readers.
#pragma once

#include <string>

#include "scene/texture.h"

namespace raycast {

// PNG and JPEG (8- or 16-bit codes, sRGB-decoded) and PFM (linear as stored). Throws Error
// naming the file for a missing, unreadable or malformed one.
Texture loadTexture(const std::string& path);

}  // namespace raycast
