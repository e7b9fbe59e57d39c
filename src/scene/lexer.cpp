#include "scene/lexer.h"

#include <algorithm>
#include <charconv>
#include <cstring>

#include <fmt/core.h>

#include "core/error.h"

namespace raycast {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isNameStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isNameChar(char c) { return isNameStart(c) || isDigit(c); }
bool isContinuationByte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

int continuationBytes(const char* from, const char* to) {
    return static_cast<int>(std::count_if(from, to, isContinuationByte));
}

}  // namespace

// Lines and columns are kept as the start of the current line and the continuation bytes since,
// rather than counted byte by byte: a token's column is then its byte offset in the line less
// those bytes. Only strings and comments may hold non-ASCII bytes (anywhere else the first is
// an error at its own position), so only they count them.
Lexer::Lexer(std::string_view text, const std::string& fileName)
    : begin_(text.data()), p_(text.data()), end_(text.data() + text.size()), file_(fileName), lineStart_(p_),
      tokenStart_(p_) {
    // A UTF-8 byte order mark (some Windows editors write one) is not part of line 1.
    if (text.substr(0, 3) == "\xEF\xBB\xBF") tokenStart_ = lineStart_ = p_ = begin_ + 3;
}

// Strings and comments end at the end of their line, so the bytes of the line before `offset`
// hold whatever continuation bytes the lexer would have counted on the way there.
void Lexer::seek(std::size_t offset, int line) {
    const char* lineStart = begin_ + offset;
    while (lineStart > begin_ && lineStart[-1] != '\n') --lineStart;
    if (lineStart == begin_ && std::string_view(begin_, static_cast<std::size_t>(end_ - begin_)).substr(0, 3) == "\xEF\xBB\xBF")
        lineStart = begin_ + 3;
    p_ = tokenStart_ = begin_ + offset;
    line_ = line;
    lineStart_ = lineStart;
    lineContinuations_ = continuationBytes(lineStart_, p_);
}

TextPos Lexer::here() const { return {line_, static_cast<int>(p_ - lineStart_) + 1 - lineContinuations_}; }

void Lexer::fail(TextPos at, const std::string& message) const {
    throw Error(SourceLocation{file_, at.line, at.column}, message);
}

void Lexer::skipBlanksAndComments() {
    while (p_ < end_) {
        const char c = *p_;
        if (c == '\n') {
            ++line_;
            lineStart_ = ++p_;
            lineContinuations_ = 0;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++p_;
        } else if (c == '#' || (c == '/' && peek(1) == '/')) {
            const char* lineEnd = static_cast<const char*>(std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_)));
            if (!lineEnd) lineEnd = end_;
            lineContinuations_ += continuationBytes(p_, lineEnd);
            p_ = lineEnd;
        } else {
            return;
        }
    }
}

Token Lexer::next() {
    skipBlanksAndComments();
    tokenStart_ = p_;
    Token token;
    token.pos = here();
    if (p_ >= end_) return token;
    const char c = *p_;
    if (isDigit(c) || c == '.' || c == '+' || c == '-') {
        readNumber(token);
    } else if (isNameStart(c)) {
        readWord(token);
    } else if (c == '"') {
        readString(token);
    } else {
        token.kind = punctuation(c);
        token.text = std::string_view(p_, 1);
        ++p_;
    }
    return token;
}

// The whole character at the cursor (all bytes of a UTF-8 sequence), for messages.
std::string Lexer::characterHere() const {
    const char* end = p_ + 1;
    while (end < end_ && isContinuationByte(*end)) ++end;
    unsigned char c = static_cast<unsigned char>(*p_);
    if (c < 0x20 || c == 0x7F) return fmt::format("U+{:04X}", c);
    return fmt::format("'{}'", std::string_view(p_, static_cast<std::size_t>(end - p_)));
}

TokenKind Lexer::punctuation(char c) const {
    switch (c) {
        case '{': return TokenKind::LeftBrace;
        case '}': return TokenKind::RightBrace;
        case '=': return TokenKind::Equals;
        case ',': return TokenKind::Comma;
        case ';': return TokenKind::Semicolon;
        default: fail(here(), fmt::format("unexpected character {}", characterHere()));
    }
}

// [+-]? (digits ('.' digits?)? | '.' digits) ([eE] [+-]? digits)?, then no name character,
// digit or dot may follow, so `1.2.3` and `2x` are one malformed number, not two tokens.
void Lexer::readNumber(Token& token) {
    const char* start = p_;
    const auto skipDigits = [this] {
        const char* from = p_;
        while (p_ < end_ && isDigit(*p_)) ++p_;
        return p_ - from;
    };
    const auto sinceStart = [&] { return std::string_view(start, static_cast<std::size_t>(p_ - start)); };
    if (peek() == '+' || peek() == '-') ++p_;
    auto digits = skipDigits();
    if (peek() == '.') {
        ++p_;
        digits += skipDigits();
    }
    if (digits == 0) {
        if (p_ - start == 1 && *start == '.') fail(token.pos, "unexpected character '.'");
        fail(token.pos, fmt::format("expected a digit after '{}'", sinceStart()));
    }
    if (peek() == 'e' || peek() == 'E') {
        ++p_;
        if (peek() == '+' || peek() == '-') ++p_;
        if (skipDigits() == 0) {
            skipMalformedTail();
            fail(token.pos, fmt::format("malformed number '{}': the exponent needs digits", sinceStart()));
        }
    }
    if (isNameChar(peek()) || peek() == '.') {
        skipMalformedTail();
        fail(token.pos, fmt::format("malformed number '{}'", sinceStart()));
    }
    token.kind = TokenKind::Number;
    token.text = sinceStart();
    // from_chars takes no leading '+'.
    const char* digitsStart = *start == '+' ? start + 1 : start;
    auto [end, ec] = std::from_chars(digitsStart, p_, token.number);
    if (ec == std::errc::result_out_of_range) fail(token.pos, fmt::format("number '{}' is out of range", token.text));
    if (ec != std::errc() || end != p_) fail(token.pos, fmt::format("malformed number '{}'", token.text));
}

void Lexer::skipMalformedTail() {
    while (isNameChar(peek()) || peek() == '.') ++p_;
}

// Names with dots (`Material.Id`): each dot must be followed by another name part.
void Lexer::readWord(Token& token) {
    const char* start = p_;
    for (;;) {
        while (p_ < end_ && isNameChar(*p_)) ++p_;
        if (peek() != '.') break;
        ++p_;
        if (!isNameStart(peek()))
            fail(token.pos, fmt::format("expected a name after '.' in '{}'",
                                        std::string_view(start, static_cast<std::size_t>(p_ - start))));
    }
    token.kind = TokenKind::Word;
    token.text = std::string_view(start, static_cast<std::size_t>(p_ - start));
}

// No escape sequences: a backslash is an ordinary character, so Windows paths need no doubling.
void Lexer::readString(Token& token) {
    const char* start = ++p_;  // past the opening quote
    while (p_ < end_ && *p_ != '"' && *p_ != '\n') ++p_;
    if (peek() != '"') fail(token.pos, "unterminated string: a string must end with '\"' on the same line");
    token.kind = TokenKind::String;
    token.text = std::string_view(start, static_cast<std::size_t>(p_ - start));
    lineContinuations_ += continuationBytes(start, p_);
    ++p_;  // closing quote
}

std::vector<Token> tokenize(std::string_view text, const std::string& fileName) {
    Lexer lexer(text, fileName);
    std::vector<Token> tokens;
    do tokens.push_back(lexer.next());
    while (tokens.back().kind != TokenKind::End);
    return tokens;
}

std::string nonFiniteHint(std::string_view word) {
    std::string lower;
    for (char c : word) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    bool nonFinite = lower == "nan" || lower == "inf" || lower == "infinity";
    return nonFinite ? " (NaN and infinity are not allowed)" : "";
}

std::string describe(const Token& token) {
    switch (token.kind) {
        case TokenKind::End: return "end of file";
        case TokenKind::String: return fmt::format("\"{}\"", token.text);
        default: return fmt::format("'{}'", token.text);
    }
}

}  // namespace raycast
