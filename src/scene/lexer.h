// Scene text -> tokens, the parser's first stage. Hand-written so every token knows the line and
// column it starts at, and so every malformed number or string is reported where it begins.
#pragma once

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
    TokenKind   kind = TokenKind::End;
    std::string text;        // as written; a string's contents without the quotes
    double      number = 0;  // the value of a Number token
    TextPos     pos;
};

// Splits `text` into tokens ending with one End token. Throws Error at `fileName` and the
// position of the first character that does not start a valid token.
std::vector<Token> tokenize(std::string_view text, const std::string& fileName);

// " (NaN and infinity are not allowed)" for the words `nan`, `inf` and `infinity` in any case,
// "" for any other word: added to messages where such a word stands instead of a number.
std::string nonFiniteHint(std::string_view word);

// How a token is named in messages: `'}'`, `'Radius'`, `'2.5'`, `"path"`, `end of file`.
std::string describe(const Token& token);

}  // namespace raycast
