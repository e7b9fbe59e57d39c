// The Mesh block (docs/scene-format.md, "Mesh"; docs/meshes.md): a triangle mesh file, placed like
// every object by Scale, Rotate and Translate (ShapeBlock::finish). Blocks naming one file share
// its triangles (Scene::meshData), read once.
#include <filesystem>

#include <fmt/format.h>

#include "scene/block_checks.h"
#include "scene/load_mesh.h"
#include "scene/shape_block.h"

namespace raycast {

MeshInstance readMeshBlock(ShapeBlock& block) {
    BlockReader& r = block.keys;
    auto file = r.string("File");
    block.finish();
    std::filesystem::path path(r.require(file, "File"));
    if (path.is_relative()) path = std::filesystem::path(block.baseDir) / path;
    const std::string name = path.lexically_normal().string();
    Scene& scene = block.scene;
    auto [known, inserted] = block.loadedFiles.emplace(name, static_cast<std::uint32_t>(scene.meshData.size()));
    if (inserted) {
        if (!std::filesystem::is_regular_file(path)) r.fail("File", fmt::format("mesh file '{}' not found", name));
        MeshGeometry geometry = loadMeshFile(name);  // errors name the mesh file and its line or byte
        if (geometry.triangleCount() == 0) r.fail("File", fmt::format("mesh file '{}' has no triangles", name));
        scene.meshData.emplace_back(name, std::move(geometry));
        scene.inputs.push_back(name);
    }
    return placeMesh(scene.meshData[known->second], known->second);
}

}  // namespace raycast
