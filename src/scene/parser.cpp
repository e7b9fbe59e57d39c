#include "scene/parser.h"

#include <fmt/core.h>

#include "core/error.h"

namespace raycast {
namespace {

class Parser {
public:
    Parser(const std::vector<Token>& tokens, const std::string& fileName) : tokens_(tokens), file_(fileName) {}

    // Blocks still open are kept on `open_` (innermost last) rather than on the call stack.
    ast::Document run() {
        ast::Document document{file_, {}};
        for (;;) {
            const Token& token = next();
            if (open_.empty()) {
                if (token.kind == TokenKind::End) return document;
                if (token.kind != TokenKind::Word)
                    fail(token, fmt::format("expected a block type, found {}", describe(token)));
                openBlock(token);
            } else if (token.kind == TokenKind::RightBrace) {
                closeBlock(document);
            } else if (token.kind == TokenKind::End) {
                const ast::Block& block = open_.back();
                fail(token, fmt::format("expected '}}' to close {} (opened at {}:{}), found end of file",
                                        block.type, block.pos.line, block.pos.column));
            } else if (token.kind != TokenKind::Word) {
                fail(token, fmt::format("expected a key or '}}' in {}, found {}", open_.back().type, describe(token)));
            } else if (peek().kind == TokenKind::LeftBrace) {
                openBlock(token);
            } else if (peek().kind == TokenKind::Equals) {
                next();
                open_.back().entries.push_back(readEntry(token));
            } else {
                fail(peek(), fmt::format("expected '=' or '{{' after '{}', found {}", token.text, describe(peek())));
            }
        }
    }

private:
    const Token& peek() const { return tokens_[index_]; }
    // The End token is never consumed, so peek() always has a token to look at.
    const Token& next() {
        const Token& token = tokens_[index_];
        if (token.kind != TokenKind::End) ++index_;
        return token;
    }

    [[noreturn]] void fail(const Token& at, const std::string& message) const {
        throw Error(SourceLocation{file_, at.pos.line, at.pos.column}, message);
    }

    void openBlock(const Token& type) {
        const Token& brace = next();
        if (brace.kind != TokenKind::LeftBrace) {
            // At the top level a key is the likely mistake: say where keys go.
            std::string hint = brace.kind == TokenKind::Equals ? " (keys belong inside a block)" : "";
            fail(brace, fmt::format("expected '{{' after block type '{}', found {}{}", type.text, describe(brace), hint));
        }
        if (open_.size() == maxBlockDepth)
            fail(type, fmt::format("blocks nested more than {} deep", maxBlockDepth));
        open_.push_back(ast::Block{type.text, type.pos, {}, {}});
    }

    void closeBlock(ast::Document& document) {
        ast::Block block = std::move(open_.back());
        open_.pop_back();
        if (open_.empty())
            document.blocks.push_back(std::move(block));
        else
            open_.back().children.push_back(std::move(block));
    }

    ast::Entry readEntry(const Token& key) {
        ast::Entry entry{key.text, key.pos, {}};
        ast::Value& value = entry.value;
        const Token& first = next();
        value.pos = first.pos;
        switch (first.kind) {
            case TokenKind::Number:
                value.kind = ast::Value::Kind::Numbers;
                value.numbers.push_back(first.number);
                while (peek().kind == TokenKind::Comma) {
                    next();
                    const Token& number = next();
                    if (number.kind != TokenKind::Number)
                        fail(number, fmt::format("expected a number after ',' in value of '{}', found {}{}", key.text,
                                                 describe(number),
                                                 number.kind == TokenKind::Word ? nonFiniteHint(number.text) : ""));
                    value.numbers.push_back(number.number);
                }
                break;
            case TokenKind::String:
                value.kind = ast::Value::Kind::String;
                value.text = first.text;
                break;
            case TokenKind::Word:
                value.kind = ast::Value::Kind::Word;
                value.text = first.text;
                break;
            default:
                fail(first, fmt::format("expected a value for '{}', found {}", key.text, describe(first)));
        }
        const Token& end = next();
        if (end.kind == TokenKind::Semicolon) return entry;
        if (end.kind == TokenKind::Number && value.kind == ast::Value::Kind::Numbers)
            fail(end, fmt::format("expected ',' between numbers in value of '{}', found {}", key.text, describe(end)));
        fail(end, fmt::format("expected ';' after value of '{}', found {}", key.text, describe(end)));
    }

    const std::vector<Token>& tokens_;
    const std::string&        file_;
    std::size_t               index_ = 0;
    std::vector<ast::Block>   open_;
};

}  // namespace

ast::Document parse(const std::vector<Token>& tokens, const std::string& fileName) {
    return Parser(tokens, fileName).run();
}

ast::Document parseText(std::string_view text, const std::string& fileName) {
    return parse(tokenize(text, fileName), fileName);
}

}  // namespace raycast
