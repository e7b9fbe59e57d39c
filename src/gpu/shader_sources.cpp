#include "gpu/shader_sources.h"

#include <stdexcept>
#include <string>

namespace raycast::gpu {

std::string_view shaderSource(std::string_view name) {
    for (std::size_t i = 0; i < shaderFileCount; ++i)
        if (shaderFiles[i].name == name) return shaderFiles[i].text;
    throw std::logic_error("no embedded shader named " + std::string(name));
}

}  // namespace raycast::gpu
