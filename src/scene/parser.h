// Tokens -> AST, the parser's middle stage (lexer, parser, then validation by the scene builder,
// as pbrt and Mitsuba parse). The grammar:
//
//   document := block* end
//   block    := word '{' item* '}'
//   item     := word '=' value ';' | block
//   value    := number (',' number)* | string | word
//
// The parser gives one top-level block at a time, which the scene builder turns into scene data
// before the next is read, so a scene of a million objects never exists as a million AST blocks.
// Parsing is iterative, with at most `maxBlockDepth` nested blocks, so a hostile file gets an
// error instead of a stack overflow.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "scene/ast.h"
#include "scene/lexer.h"

namespace raycast {

inline constexpr std::size_t maxBlockDepth = 64;

class Parser {
public:
    // The text must outlive the parser and the blocks it gives (they point into it).
    Parser(std::string_view text, const std::string& fileName);
    // Reads from `offset`, a place between top-level blocks on line `line` (Lexer::seek).
    Parser(std::string_view text, const std::string& fileName, std::size_t offset, int line);

    // The next top-level block, valid until the next call; nullptr at the end of the text.
    // Throws Error at the first token that does not fit the grammar.
    const ast::Block* next();

    std::size_t offset() const { return lexer_.offset(); }  // bytes of the text read so far

    // Where the next top-level block's type word starts (the text's size at its end): valid
    // between calls of next(), when the parser has read one token past the block it gave.
    std::size_t nextOffset() const { return lexer_.tokenOffset(); }
    int         nextLine() const { return ahead_.pos.line; }

    // Goes on from `offset`, a place between top-level blocks on line `line` (Lexer::seek).
    void seek(std::size_t offset, int line);

private:
    Token take();  // the current token, moving on (the End token is never passed)
    const Token& peek() const { return ahead_; }
    [[noreturn]] void fail(const Token& at, const std::string& message) const;
    void openBlock(const Token& type);
    void closeBlock();
    void readEntry(const Token& key);

    Lexer              lexer_;
    const std::string& file_;
    Token              ahead_;
    // The blocks still open, outermost first, as a stack rather than recursion; open_[0] is the
    // top-level block and entries past depth_ are kept only for their storage.
    std::vector<ast::Block> open_;
    std::size_t             depth_ = 0;
};

// Every block of `text` (for tests and tools; the scene loader takes them one at a time).
ast::Document parseText(std::string_view text, const std::string& fileName);

}  // namespace raycast
