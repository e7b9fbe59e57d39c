// Scene text -> validated Scene: gives the blocks of scene/ast.h their meaning
// (docs/scene-format.md) as the parser reads them, one top-level block at a time. Throws Error at
// the first invalid block, key or value, in file order; material ids are resolved after all
// blocks are read, so materials may follow the objects that use them.
#pragma once

#include <string>
#include <string_view>

#include "scene/memory_budget.h"
#include "scene/scene.h"

namespace raycast {

// `fileName` names the text in messages, `baseDir` resolves relative `File` paths (the scene
// file's folder); `memory` gains the estimate of what the scene needs, and a block that would
// take it past its bound is an error.
Scene buildScene(std::string_view text, const std::string& fileName, const std::string& baseDir, MemoryBudget& memory);

}  // namespace raycast
