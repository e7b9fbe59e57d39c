#include "scene/lexer.h"

#include <charconv>

#include <fmt/core.h>

#include "core/error.h"

namespace raycast {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isNameStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isNameChar(char c) { return isNameStart(c) || isDigit(c); }
bool isContinuationByte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// Walks the text byte by byte, keeping the line and column of the next character.
class Lexer {
public:
    Lexer(std::string_view text, const std::string& fileName) : text_(text), file_(fileName) {
        // A UTF-8 byte order mark (some Windows editors write one) is not part of line 1.
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") offset_ = 3;
    }

    std::vector<Token> run() {
        std::vector<Token> tokens;
        for (;;) {
            skipBlanksAndComments();
            Token token;
            token.pos = pos_;
            if (atEnd()) {
                tokens.push_back(std::move(token));
                return tokens;
            }
            char c = peek();
            if (isDigit(c) || c == '.' || c == '+' || c == '-') {
                readNumber(token);
            } else if (isNameStart(c)) {
                readWord(token);
            } else if (c == '"') {
                readString(token);
            } else {
                token.kind = punctuation(c);
                token.text = std::string(1, c);
                advance();
            }
            tokens.push_back(std::move(token));
        }
    }

private:
    bool atEnd() const { return offset_ >= text_.size(); }
    char peek(std::size_t ahead = 0) const {
        return offset_ + ahead < text_.size() ? text_[offset_ + ahead] : '\0';
    }
    void advance() {
        char c = text_[offset_++];
        if (c == '\n') {
            ++pos_.line;
            pos_.column = 1;
        } else if (!isContinuationByte(c)) {
            ++pos_.column;
        }
    }

    [[noreturn]] void fail(TextPos at, const std::string& message) const {
        throw Error(SourceLocation{file_, at.line, at.column}, message);
    }

    void skipBlanksAndComments() {
        while (!atEnd()) {
            char c = peek();
            if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
                advance();
            } else if (c == '#' || (c == '/' && peek(1) == '/')) {
                while (!atEnd() && peek() != '\n') advance();
            } else {
                return;
            }
        }
    }

    // The whole character at the cursor (all bytes of a UTF-8 sequence), for messages.
    std::string characterHere() const {
        std::size_t end = offset_ + 1;
        while (end < text_.size() && isContinuationByte(text_[end])) ++end;
        unsigned char c = static_cast<unsigned char>(text_[offset_]);
        if (c < 0x20 || c == 0x7F) return fmt::format("U+{:04X}", c);
        return fmt::format("'{}'", text_.substr(offset_, end - offset_));
    }

    TokenKind punctuation(char c) const {
        switch (c) {
            case '{': return TokenKind::LeftBrace;
            case '}': return TokenKind::RightBrace;
            case '=': return TokenKind::Equals;
            case ',': return TokenKind::Comma;
            case ';': return TokenKind::Semicolon;
            default: fail(pos_, fmt::format("unexpected character {}", characterHere()));
        }
    }

    std::size_t skipDigits() {
        std::size_t count = 0;
        for (; isDigit(peek()); ++count) advance();
        return count;
    }

    // [+-]? (digits ('.' digits?)? | '.' digits) ([eE] [+-]? digits)?, then no name character,
    // digit or dot may follow, so `1.2.3` and `2x` are one malformed number, not two tokens.
    void readNumber(Token& token) {
        std::size_t start = offset_;
        if (peek() == '+' || peek() == '-') advance();
        std::size_t digits = skipDigits();
        if (peek() == '.') {
            advance();
            digits += skipDigits();
        }
        if (digits == 0) {
            if (offset_ - start == 1 && text_[start] == '.') fail(token.pos, "unexpected character '.'");
            fail(token.pos, fmt::format("expected a digit after '{}'", text_.substr(start, offset_ - start)));
        }
        if (peek() == 'e' || peek() == 'E') {
            advance();
            if (peek() == '+' || peek() == '-') advance();
            if (skipDigits() == 0) {
                skipMalformedTail();
                fail(token.pos, fmt::format("malformed number '{}': the exponent needs digits",
                                            text_.substr(start, offset_ - start)));
            }
        }
        if (isNameChar(peek()) || peek() == '.') {
            skipMalformedTail();
            fail(token.pos, fmt::format("malformed number '{}'", text_.substr(start, offset_ - start)));
        }
        token.kind = TokenKind::Number;
        token.text = std::string(text_.substr(start, offset_ - start));
        // from_chars takes no leading '+'.
        std::string_view digitsText = token.text;
        if (digitsText.front() == '+') digitsText.remove_prefix(1);
        auto [end, ec] = std::from_chars(digitsText.data(), digitsText.data() + digitsText.size(), token.number);
        if (ec == std::errc::result_out_of_range)
            fail(token.pos, fmt::format("number '{}' is out of range", token.text));
        if (ec != std::errc() || end != digitsText.data() + digitsText.size())
            fail(token.pos, fmt::format("malformed number '{}'", token.text));
    }

    void skipMalformedTail() {
        while (isNameChar(peek()) || peek() == '.') advance();
    }

    // Names with dots (`Material.Id`): each dot must be followed by another name part.
    void readWord(Token& token) {
        std::size_t start = offset_;
        for (;;) {
            while (isNameChar(peek())) advance();
            if (peek() != '.') break;
            advance();
            if (!isNameStart(peek()))
                fail(token.pos, fmt::format("expected a name after '.' in '{}'", text_.substr(start, offset_ - start)));
        }
        token.kind = TokenKind::Word;
        token.text = std::string(text_.substr(start, offset_ - start));
    }

    // No escape sequences: a backslash is an ordinary character, so Windows paths need no doubling.
    void readString(Token& token) {
        advance();  // opening quote
        std::size_t start = offset_;
        while (!atEnd() && peek() != '"' && peek() != '\n') advance();
        if (peek() != '"') fail(token.pos, "unterminated string: a string must end with '\"' on the same line");
        token.kind = TokenKind::String;
        token.text = std::string(text_.substr(start, offset_ - start));
        advance();  // closing quote
    }

    std::string_view   text_;
    const std::string& file_;
    std::size_t        offset_ = 0;
    TextPos            pos_{1, 1};
};

}  // namespace

std::vector<Token> tokenize(std::string_view text, const std::string& fileName) {
    return Lexer(text, fileName).run();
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
