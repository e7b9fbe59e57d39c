// Reading one object block of a scene file into the geometry of its kind. Each kind of
// geometry/registry.h has a reader, read<Kind>Block, in its own file (scene/blocks/<kind>.cpp),
// which the builder's table of block types finds through the registry (scene/build.cpp). A
// reader asks for its kind's keys, calls finish() (which also reads the object's Material.Id
// and rejects unknown keys), checks the values and returns the shape; the builder then adds it
// to the scene as one object.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "scene/block_reader.h"
#include "scene/memory_budget.h"
#include "scene/scene.h"

namespace raycast {

class ShapeBlock {
public:
    ShapeBlock(BlockReader& keys, Scene& scene, const std::string& baseDir, const std::string& sceneFile,
               std::map<std::string, std::uint32_t>& loadedFiles, MemoryBudget& memory)
        : keys(keys), scene(scene), baseDir(baseDir), sceneFile(sceneFile), loadedFiles(loadedFiles), memory(memory) {}

    BlockReader&       keys;       // the block's typed getters
    Scene&             scene;      // the scene so far: where a kind keeps what its objects share
                                   // (a mesh file's triangles in Scene::meshData; Scene::inputs)
    const std::string& baseDir;    // resolves relative `File` paths (the scene file's folder)
    const std::string& sceneFile;  // the scene file's name, for readers of nested blocks
    std::map<std::string, std::uint32_t>& loadedFiles;  // files read by earlier blocks, to their
                                                        // index in Scene::meshData
    MemoryBudget&      memory;     // the scene's memory estimate, which what a block reads adds to

    // Call once the kind's keys have been asked for: reads the keys every object block takes
    // (`Material.Id`; `Scale`, `Rotate`, `Translate` into worldFromObject) and throws for any
    // key or nested block the reader did not ask for (BlockReader::finish).
    void finish();

    // A material for a part of the object's surface (a CSG operand) rather than the whole:
    // the reader gives the part's Material.Id; the builder resolves it with the others and
    // hands the material's index to setPartMaterial(shape, part, index) of the kind.
    struct PartMaterial {
        std::uint32_t  part;
        int            id;
        TextPos        where;  // in the scene file
    };
    std::vector<PartMaterial> partMaterials;

    std::optional<int> materialId;  // the object's Material.Id, once finish() has read it
    TextPos            materialAt;  // where its value stands in the scene file (a position rather than a
                                    // SourceLocation: no copy of the file name for every object)
    Affine             worldFromObject;  // where the object stands (its shape is in its own coordinates):
                                         // Scale, then Rotate (degrees about x, y, z), then Translate
};

// A kind whose reader touches nothing but its block (no file, no array of the scene that other
// blocks share, no memory estimate of its own, no part materials): its blocks may be read on any
// thread, into arrays of their own (scene/scene_chunks.h). Mesh blocks read files, Blob blocks
// molecule files and trajectories, CSG blocks place their operands in the scene's arrays.
template <class Shape>
inline constexpr bool readsOnlyItsBlock =
    !std::is_same_v<Shape, MeshInstance> && !std::is_same_v<Shape, Blob> && !std::is_same_v<Shape, Csg>;

// The readers, one per kind of the registry: `Plane readPlaneBlock(ShapeBlock&)`, ...
#define RAYCAST_SHAPE_READER(Kind, Type, array, gpu) Type read##Kind##Block(ShapeBlock& block);
RAYCAST_SHAPES(RAYCAST_SHAPE_READER)
#undef RAYCAST_SHAPE_READER

}  // namespace raycast
