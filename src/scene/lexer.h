// Scene text -> tokens, the parser's first stage. Hand-written so every token knows the line and
// column it starts at, and so every malformed number or string is reported where it begins.
// The lexer is pulled one token at a time and its tokens point into the text, so reading a
// scene makes no copy of it (docs/limits.md, "Memory").
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace raycast {

// 1-based position in the scene text; the column counts characters (UTF-8 code points) of the
// line, so it matches what an editor shows for non-ASCII comments and strings.
struct TextPos {
    int line = 0;
    int column = 0;
};

enum class TokenKind { Number, String, Word, LeftBrace, RightBrace, Equals, Comma, Semicolon, End };

struct Token {
    TokenKind        kind = TokenKind::End;
    std::string_view text;        // as written, in the scanned text; a string's contents without the quotes
    double           number = 0;  // the value of a Number token
    TextPos          pos;
};

// Splits text into tokens on demand. The text must outlive the lexer and its tokens.
class Lexer {
public:
    Lexer(std::string_view text, const std::string& fileName);

    // Moves to `offset`, the start of a token (or a blank) on line `line`, as if every byte before
    // had been read: the position of the tokens from there on is what reading the whole text would
    // give. For parsing a text's parts on several threads (scene/scene_chunks.h); the caller knows
    // the line, since counting it is the one thing a jump cannot do for free.
    void seek(std::size_t offset, int line);

    // The next token; End at the end of the text, and again on every later call. Throws Error
    // at the file name and the position of the first character that does not start a valid token.
    Token next();

    // Bytes of the text consumed so far, for progress and memory estimates.
    std::size_t offset() const { return static_cast<std::size_t>(p_ - begin_); }

    // Where the token last returned by next() starts (past its blanks and comments), as an offset.
    std::size_t tokenOffset() const { return static_cast<std::size_t>(tokenStart_ - begin_); }

private:
    [[noreturn]] void fail(TextPos at, const std::string& message) const;
    void              skipBlanksAndComments();
    TextPos           here() const;
    std::string       characterHere() const;
    TokenKind         punctuation(char c) const;
    void              readNumber(Token& token);
    void              readWord(Token& token);
    void              readString(Token& token);
    void              skipMalformedTail();
    char              peek(std::size_t ahead = 0) const { return p_ + ahead < end_ ? p_[ahead] : '\0'; }

    const char*        begin_;
    const char*        p_;
    const char*        end_;
    const std::string& file_;
    int                line_ = 1;
    const char*        lineStart_;            // first byte of the current line
    const char*        tokenStart_;           // first byte of the token last returned
    int                lineContinuations_ = 0;  // UTF-8 continuation bytes between lineStart_ and p_
};

// Every token of `text`, ending with one End token (for tests and tools; the scene loader pulls
// tokens from a Lexer instead).
std::vector<Token> tokenize(std::string_view text, const std::string& fileName);

// " (NaN and infinity are not allowed)" for the words `nan`, `inf` and `infinity` in any case,
// "" for any other word: added to messages where such a word stands instead of a number.
std::string nonFiniteHint(std::string_view word);

// How a token is named in messages: `'}'`, `'Radius'`, `'2.5'`, `"path"`, `end of file`.
std::string describe(const Token& token);

}  // namespace raycast
