// Tokens -> AST, the parser's middle stage (lexer, parser, then validation by the scene builder,
// as pbrt and Mitsuba parse). The grammar:
//
//   document := block* end
//   block    := word '{' item* '}'
//   item     := word '=' value ';' | block
//   value    := number (',' number)* | string | word
//
// Parsing is iterative, with at most `maxBlockDepth` nested blocks, so a hostile file gets an
// error instead of a stack overflow.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/ast.h"
#include "scene/lexer.h"

namespace raycast {

inline constexpr std::size_t maxBlockDepth = 64;

// Throws Error at the first token that does not fit the grammar; `tokens` ends with an End token.
ast::Document parse(const std::vector<Token>& tokens, const std::string& fileName);

// tokenize + parse.
ast::Document parseText(std::string_view text, const std::string& fileName);

}  // namespace raycast
