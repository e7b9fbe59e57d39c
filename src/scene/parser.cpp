#include "scene/parser.h"

#include <fmt/core.h>

#include "core/error.h"

namespace raycast {

Parser::Parser(std::string_view text, const std::string& fileName) : lexer_(text, fileName), file_(fileName) {
    ahead_ = lexer_.next();
}

Parser::Parser(std::string_view text, const std::string& fileName, std::size_t offset, int line)
    : lexer_(text, fileName), file_(fileName) {
    seek(offset, line);
}

void Parser::seek(std::size_t offset, int line) {
    lexer_.seek(offset, line);
    ahead_ = lexer_.next();
}

Token Parser::take() {
    Token token = ahead_;
    if (token.kind != TokenKind::End) ahead_ = lexer_.next();
    return token;
}

void Parser::fail(const Token& at, const std::string& message) const {
    throw Error(SourceLocation{file_, at.pos.line, at.pos.column}, message);
}

const ast::Block* Parser::next() {
    depth_ = 0;
    for (;;) {
        const Token token = take();
        if (depth_ == 0) {
            if (token.kind == TokenKind::End) return nullptr;
            if (token.kind != TokenKind::Word) fail(token, fmt::format("expected a block type, found {}", describe(token)));
            openBlock(token);
        } else if (token.kind == TokenKind::RightBrace) {
            closeBlock();
            if (depth_ == 0) return &open_[0];
        } else if (token.kind == TokenKind::End) {
            const ast::Block& block = open_[depth_ - 1];
            fail(token, fmt::format("expected '}}' to close {} (opened at {}:{}), found end of file", block.type,
                                    block.pos.line, block.pos.column));
        } else if (token.kind != TokenKind::Word) {
            fail(token, fmt::format("expected a key or '}}' in {}, found {}", open_[depth_ - 1].type, describe(token)));
        } else if (peek().kind == TokenKind::LeftBrace) {
            openBlock(token);
        } else if (peek().kind == TokenKind::Equals) {
            take();
            readEntry(token);
        } else {
            fail(peek(), fmt::format("expected '=' or '{{' after '{}', found {}", token.text, describe(peek())));
        }
    }
}

void Parser::openBlock(const Token& type) {
    const Token brace = take();
    if (brace.kind != TokenKind::LeftBrace) {
        // At the top level a key is the likely mistake: say where keys go.
        std::string hint = brace.kind == TokenKind::Equals ? " (keys belong inside a block)" : "";
        fail(brace, fmt::format("expected '{{' after block type '{}', found {}{}", type.text, describe(brace), hint));
    }
    if (depth_ == maxBlockDepth) fail(type, fmt::format("blocks nested more than {} deep", maxBlockDepth));
    if (depth_ == open_.size()) open_.emplace_back();
    ast::Block& block = open_[depth_++];
    block.type = type.text;
    block.pos = type.pos;
    block.entries.clear();
    block.children.clear();
    block.numbers.clear();
}

// A nested block moves into its parent (its arrays move with it, so the numbers its values
// point at stay where they are).
void Parser::closeBlock() {
    --depth_;
    if (depth_ > 0) open_[depth_ - 1].children.push_back(std::move(open_[depth_]));
}

void Parser::readEntry(const Token& key) {
    ast::Block& block = open_[depth_ - 1];
    ast::Entry entry{key.text, key.pos, {}};
    ast::Value& value = entry.value;
    const Token first = take();
    value.pos = first.pos;
    switch (first.kind) {
        case TokenKind::Number:
            value.kind = ast::Value::Kind::Numbers;
            value.first = block.numbers.size();
            block.numbers.push_back(first.number);
            while (peek().kind == TokenKind::Comma) {
                take();
                const Token number = take();
                if (number.kind != TokenKind::Number)
                    fail(number, fmt::format("expected a number after ',' in value of '{}', found {}{}", key.text,
                                             describe(number),
                                             number.kind == TokenKind::Word ? nonFiniteHint(number.text) : ""));
                block.numbers.push_back(number.number);
            }
            value.count = block.numbers.size() - value.first;
            break;
        case TokenKind::String:
            value.kind = ast::Value::Kind::String;
            value.text = first.text;
            break;
        case TokenKind::Word:
            value.kind = ast::Value::Kind::Word;
            value.text = first.text;
            break;
        default: fail(first, fmt::format("expected a value for '{}', found {}", key.text, describe(first)));
    }
    const Token end = take();
    if (end.kind == TokenKind::Semicolon) {
        block.entries.push_back(entry);
        return;
    }
    if (end.kind == TokenKind::Number && value.kind == ast::Value::Kind::Numbers)
        fail(end, fmt::format("expected ',' between numbers in value of '{}', found {}", key.text, describe(end)));
    fail(end, fmt::format("expected ';' after value of '{}', found {}", key.text, describe(end)));
}

ast::Document parseText(std::string_view text, const std::string& fileName) {
    ast::Document document{fileName, {}};
    Parser parser(text, fileName);
    while (const ast::Block* block = parser.next()) document.blocks.push_back(*block);
    return document;
}

}  // namespace raycast
