// Scene text -> validated Scene: gives the blocks of scene/ast.h their meaning
// (docs/scene-format.md) as the parser reads them, one top-level block at a time. Throws Error at
// the first invalid block, key or value, in file order; material ids are resolved after all
// blocks are read, so materials may follow the objects that use them.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "scene/memory_budget.h"
#include "scene/scene.h"

namespace raycast {

// `fileName` names the text in messages, `baseDir` resolves relative `File` paths (the scene
// file's folder); `memory` gains the estimate of what the scene needs, and a block that would
// take it past its bound is an error.
// The text's object blocks are read on up to `threads` threads (0: every core) once the text
// holds two chunks of `minChunkBytes` (scene/scene_chunks.h); the scene, and the first error
// with its message and place, are the same for any number of threads.
inline constexpr std::size_t sceneChunkBytes = std::size_t{1} << 20;
Scene buildScene(std::string_view text, const std::string& fileName, const std::string& baseDir, MemoryBudget& memory,
                 int threads = 1, std::size_t minChunkBytes = sceneChunkBytes);

}  // namespace raycast
