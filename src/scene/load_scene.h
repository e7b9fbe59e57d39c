// Reading a scene: text -> tokens -> AST -> validated Scene. Throws Error with the
// file:line:column of the first problem; nothing is returned unless the whole scene is valid.
#pragma once

#include <string>
#include <string_view>

#include "scene/memory_budget.h"
#include "scene/scene.h"

namespace raycast {

// Reads and validates the scene file at `path`; relative paths inside it are relative to its
// folder; `threads` (0: every core) read the text's object blocks (scene/build.h). `memory`
// receives the estimate of what the scene needs (docs/limits.md, "Memory"); without it the
// bound is the memory the machine has available.
Scene loadSceneFile(const std::string& path, MemoryBudget& memory, int threads = 1);
Scene loadSceneFile(const std::string& path);

// Validates scene text already in memory; `fileName` is used in messages, `baseDir` resolves
// relative paths named in the scene.
Scene loadSceneText(std::string_view text, const std::string& fileName, const std::string& baseDir, MemoryBudget& memory,
                    int threads = 1);
Scene loadSceneText(std::string_view text, const std::string& fileName, const std::string& baseDir = ".");

}  // namespace raycast
