#include "scene/lexer.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "error_text.h"

namespace raycast {
namespace {

std::vector<Token> lex(std::string_view text) { return tokenize(text, "t.scene"); }

std::string lexError(std::string_view text) { return errorText([&] { lex(text); }); }

TEST(Lexer, PunctuationWordsAndPositions) {
    auto tokens = lex("Sphere {\n  Radius = 2;\n}");
    ASSERT_EQ(tokens.size(), 8u);
    EXPECT_EQ(tokens[0].kind, TokenKind::Word);
    EXPECT_EQ(tokens[0].text, "Sphere");
    EXPECT_EQ(tokens[1].kind, TokenKind::LeftBrace);
    EXPECT_EQ(tokens[2].text, "Radius");
    EXPECT_EQ(tokens[2].pos.line, 2);
    EXPECT_EQ(tokens[2].pos.column, 3);
    EXPECT_EQ(tokens[3].kind, TokenKind::Equals);
    EXPECT_EQ(tokens[4].kind, TokenKind::Number);
    EXPECT_EQ(tokens[4].number, 2);
    EXPECT_EQ(tokens[5].kind, TokenKind::Semicolon);
    EXPECT_EQ(tokens[6].kind, TokenKind::RightBrace);
    EXPECT_EQ(tokens[6].pos.line, 3);
}

TEST(Lexer, EndTokenSitsAfterTheLastCharacter) {
    auto tokens = lex("a\nbc");
    ASSERT_EQ(tokens.size(), 3u);
    EXPECT_EQ(tokens[2].kind, TokenKind::End);
    EXPECT_EQ(tokens[2].pos.line, 2);
    EXPECT_EQ(tokens[2].pos.column, 3);
    EXPECT_EQ(describe(tokens[2]), "end of file");
}

TEST(Lexer, DottedWords) {
    auto tokens = lex("Material.Id a.b.c_2");
    EXPECT_EQ(tokens[0].text, "Material.Id");
    EXPECT_EQ(tokens[1].text, "a.b.c_2");
}

TEST(Lexer, NumberForms) {
    auto tokens = lex("-2 0.5 .5 -.5 +3 5. 1e-3 2.5E+2 -1e2");
    std::vector<double> expected = {-2, 0.5, 0.5, -0.5, 3, 5, 1e-3, 250, -100};
    ASSERT_EQ(tokens.size(), expected.size() + 1);
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(tokens[i].kind, TokenKind::Number) << i;
        EXPECT_DOUBLE_EQ(tokens[i].number, expected[i]) << i;
    }
    EXPECT_EQ(tokens[6].text, "1e-3");
}

TEST(Lexer, CommaSeparatedNegativeNumbers) {
    auto tokens = lex("1,-2,-3");
    ASSERT_EQ(tokens.size(), 6u);
    EXPECT_EQ(tokens[2].number, -2);
    EXPECT_EQ(tokens[3].kind, TokenKind::Comma);
}

TEST(Lexer, NanAndInfAreWordsNotNumbers) {
    auto tokens = lex("nan inf Infinity");
    EXPECT_EQ(tokens[0].kind, TokenKind::Word);
    EXPECT_EQ(tokens[1].kind, TokenKind::Word);
    EXPECT_EQ(nonFiniteHint(tokens[0].text), " (NaN and infinity are not allowed)");
    EXPECT_EQ(nonFiniteHint(tokens[1].text), " (NaN and infinity are not allowed)");
    EXPECT_EQ(nonFiniteHint(tokens[2].text), " (NaN and infinity are not allowed)");
    EXPECT_EQ(nonFiniteHint("info"), "");
}

TEST(Lexer, CommentsRunToTheEndOfTheLine) {
    auto tokens = lex("a // b { c\n# d ; e\nf#g\n");
    ASSERT_EQ(tokens.size(), 3u);
    EXPECT_EQ(tokens[0].text, "a");
    EXPECT_EQ(tokens[1].text, "f");
    EXPECT_EQ(tokens[1].pos.line, 3);
}

TEST(Lexer, StringsKeepBackslashesAndComments) {
    auto tokens = lex(R"(File = "C:\meshes\bunny.obj // not a comment";)");
    EXPECT_EQ(tokens[2].kind, TokenKind::String);
    EXPECT_EQ(tokens[2].text, R"(C:\meshes\bunny.obj // not a comment)");
    EXPECT_EQ(describe(tokens[2]), R"("C:\meshes\bunny.obj // not a comment")");
}

TEST(Lexer, ColumnsCountCharactersNotBytes) {
    auto tokens = lex("\"é\" x");
    EXPECT_EQ(tokens[1].pos.column, 5);
}

TEST(Lexer, ByteOrderMarkIsSkipped) {
    auto tokens = lex("\xEF\xBB\xBFImage");
    EXPECT_EQ(tokens[0].text, "Image");
    EXPECT_EQ(tokens[0].pos.column, 1);
}

TEST(Lexer, CrLfLineEnds) {
    auto tokens = lex("a\r\nb");
    EXPECT_EQ(tokens[1].pos.line, 2);
    EXPECT_EQ(tokens[1].pos.column, 1);
}

TEST(Lexer, UnterminatedStringIsReportedAtItsOpeningQuote) {
    EXPECT_EQ(lexError("File = \"abc;\n}"),
              "t.scene:1:8: error: unterminated string: a string must end with '\"' on the same line");
    EXPECT_EQ(lexError("\n  \"abc"),
              "t.scene:2:3: error: unterminated string: a string must end with '\"' on the same line");
}

TEST(Lexer, MalformedNumbers) {
    EXPECT_EQ(lexError("x = 1.2.3;"), "t.scene:1:5: error: malformed number '1.2.3'");
    EXPECT_EQ(lexError("x = 2x;"), "t.scene:1:5: error: malformed number '2x'");
    EXPECT_EQ(lexError("x = 1e;"), "t.scene:1:5: error: malformed number '1e': the exponent needs digits");
    EXPECT_EQ(lexError("x = 1e+;"), "t.scene:1:5: error: malformed number '1e+': the exponent needs digits");
    EXPECT_EQ(lexError("x = - 1;"), "t.scene:1:5: error: expected a digit after '-'");
    EXPECT_EQ(lexError("x = -.;"), "t.scene:1:5: error: expected a digit after '-.'");
}

TEST(Lexer, NumberOutOfRange) {
    EXPECT_EQ(lexError("x = 1e999;"), "t.scene:1:5: error: number '1e999' is out of range");
    EXPECT_EQ(lexError("x = -1e-400;"), "t.scene:1:5: error: number '-1e-400' is out of range");
}

TEST(Lexer, UnexpectedCharacters) {
    EXPECT_EQ(lexError("a @"), "t.scene:1:3: error: unexpected character '@'");
    EXPECT_EQ(lexError("a / b"), "t.scene:1:3: error: unexpected character '/'");
    EXPECT_EQ(lexError("a ."), "t.scene:1:3: error: unexpected character '.'");
    EXPECT_EQ(lexError("é"), "t.scene:1:1: error: unexpected character 'é'");
    EXPECT_EQ(lexError(std::string_view("a\0", 2)), "t.scene:1:2: error: unexpected character U+0000");
}

TEST(Lexer, DotMustBeFollowedByAName) {
    EXPECT_EQ(lexError("Material. = 1;"), "t.scene:1:1: error: expected a name after '.' in 'Material.'");
    EXPECT_EQ(lexError("a.1"), "t.scene:1:1: error: expected a name after '.' in 'a.'");
}

}  // namespace
}  // namespace raycast
