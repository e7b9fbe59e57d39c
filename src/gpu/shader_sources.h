// The GLSL files of src/gpu/shaders/, embedded in the program at build time
// (cmake/embed_shaders.cmake), so that the renderer needs no files beside the executable.
#pragma once

#include <cstddef>
#include <string_view>

namespace raycast::gpu {

struct ShaderFile {
    std::string_view name;  // the file's name under src/gpu/shaders/
    std::string_view text;
};

extern const ShaderFile shaderFiles[];
extern const std::size_t shaderFileCount;

// The text of shader file `name`; an unknown name is a programming error and throws.
std::string_view shaderSource(std::string_view name);

}  // namespace raycast::gpu
