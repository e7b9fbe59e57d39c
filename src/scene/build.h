// AST -> validated Scene: gives the blocks of scene/ast.h their meaning (docs/scene-format.md).
// Throws Error at the first invalid block, key or value; material ids are resolved after all
// blocks are read, so materials may follow the objects that use them.
#pragma once

#include <string>

#include "scene/ast.h"
#include "scene/scene.h"

namespace raycast {

// `baseDir` resolves relative `File` paths (the scene file's folder).
Scene buildScene(const ast::Document& document, const std::string& baseDir = ".");

}  // namespace raycast
