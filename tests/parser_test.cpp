#include "scene/parser.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "error_text.h"

namespace raycast {
namespace {

ast::Document parseScene(std::string_view text) { return parseText(text, "t.scene"); }

std::string parseError(std::string_view text) { return errorText([&] { parseScene(text); }); }

TEST(Parser, NotesExample) {
    auto doc = parseScene(
        "Light { Position = 0.0, 240.0, -100.0; Intensity = 1.0, 1.0, 1.0 ; }\n"
        "Sphere { Center = 20.0, 20.0, 0.0; Radius = 9.0; Material.Id = 0; }\n");
    EXPECT_EQ(doc.file, "t.scene");
    ASSERT_EQ(doc.blocks.size(), 2u);
    const ast::Block& light = doc.blocks[0];
    EXPECT_EQ(light.type, "Light");
    ASSERT_EQ(light.entries.size(), 2u);
    EXPECT_EQ(light.entries[0].key, "Position");
    EXPECT_EQ(light.entries[0].value.kind, ast::Value::Kind::Numbers);
    const std::span<const double> position = light.numbersOf(light.entries[0].value);
    EXPECT_EQ(std::vector<double>(position.begin(), position.end()), (std::vector<double>{0, 240, -100}));
    EXPECT_EQ(light.entries[0].value.pos.column, 20);
    const ast::Block& sphere = doc.blocks[1];
    EXPECT_EQ(sphere.pos.line, 2);
    EXPECT_EQ(sphere.pos.column, 1);
    EXPECT_EQ(sphere.entries[2].key, "Material.Id");
    EXPECT_EQ(sphere.entries[2].pos.column, 50);
}

TEST(Parser, StringsWordsAndNestedBlocks) {
    auto doc = parseScene(
        "Blob {\n"
        "  File = \"a.pdb\";\n"
        "  Atom { Center = 0, 0, 0; }\n"
        "  Capped = true;\n"
        "  Atom { Inner { } }\n"
        "}\n");
    ASSERT_EQ(doc.blocks.size(), 1u);
    const ast::Block& blob = doc.blocks[0];
    ASSERT_EQ(blob.entries.size(), 2u);
    EXPECT_EQ(blob.entries[0].value.kind, ast::Value::Kind::String);
    EXPECT_EQ(blob.entries[0].value.text, "a.pdb");
    EXPECT_EQ(blob.entries[1].value.kind, ast::Value::Kind::Word);
    EXPECT_EQ(blob.entries[1].value.text, "true");
    ASSERT_EQ(blob.children.size(), 2u);
    EXPECT_EQ(blob.children[0].type, "Atom");
    EXPECT_EQ(blob.children[0].pos.line, 3);
    EXPECT_EQ(blob.children[0].entries[0].key, "Center");
    ASSERT_EQ(blob.children[1].children.size(), 1u);
    EXPECT_EQ(blob.children[1].children[0].type, "Inner");
}

TEST(Parser, EmptyInputAndEmptyBlocks) {
    EXPECT_TRUE(parseScene("").blocks.empty());
    EXPECT_TRUE(parseScene("  // only a comment\n").blocks.empty());
    auto doc = parseScene("Image {}");
    ASSERT_EQ(doc.blocks.size(), 1u);
    EXPECT_TRUE(doc.blocks[0].entries.empty());
}

TEST(Parser, MissingSemicolon) {
    EXPECT_EQ(parseError("Sphere {\n  Radius = 9.0 }"), "t.scene:2:16: error: expected ';' after value of 'Radius', found '}'");
    EXPECT_EQ(parseError("Mesh { File = \"a.obj\" Scale = 2; }"),
              "t.scene:1:23: error: expected ';' after value of 'File', found 'Scale'");
}

TEST(Parser, NumbersWithoutCommas) {
    EXPECT_EQ(parseError("Sphere { Center = 1 2 3; }"),
              "t.scene:1:21: error: expected ',' between numbers in value of 'Center', found '2'");
}

TEST(Parser, NumberExpectedAfterComma) {
    EXPECT_EQ(parseError("Sphere { Center = 1, 2, ; }"),
              "t.scene:1:25: error: expected a number after ',' in value of 'Center', found ';'");
    EXPECT_EQ(parseError("Sphere { Center = 1, nan, 2; }"),
              "t.scene:1:22: error: expected a number after ',' in value of 'Center', found 'nan' "
              "(NaN and infinity are not allowed)");
}

TEST(Parser, MissingValue) {
    EXPECT_EQ(parseError("Sphere { Radius = ; }"), "t.scene:1:19: error: expected a value for 'Radius', found ';'");
    EXPECT_EQ(parseError("Sphere { Radius = }"), "t.scene:1:19: error: expected a value for 'Radius', found '}'");
}

TEST(Parser, MissingEquals) {
    EXPECT_EQ(parseError("Sphere { Radius 2; }"), "t.scene:1:17: error: expected '=' or '{' after 'Radius', found '2'");
}

TEST(Parser, KeyExpected) {
    EXPECT_EQ(parseError("Sphere { 2; }"), "t.scene:1:10: error: expected a key or '}' in Sphere, found '2'");
    EXPECT_EQ(parseError("Sphere { ; }"), "t.scene:1:10: error: expected a key or '}' in Sphere, found ';'");
}

TEST(Parser, UnclosedBlock) {
    EXPECT_EQ(parseError("Image {\n  Width = 2;\n"),
              "t.scene:3:1: error: expected '}' to close Image (opened at 1:1), found end of file");
    EXPECT_EQ(parseError("Blob { Atom { Center = 0, 0, 0; }"),
              "t.scene:1:34: error: expected '}' to close Blob (opened at 1:1), found end of file");
}

TEST(Parser, BlockTypeExpected) {
    EXPECT_EQ(parseError("Image { } }"), "t.scene:1:11: error: expected a block type, found '}'");
    EXPECT_EQ(parseError("\"Image\" { }"), "t.scene:1:1: error: expected a block type, found \"Image\"");
}

TEST(Parser, BraceExpectedAfterBlockType) {
    EXPECT_EQ(parseError("Width = 640;"),
              "t.scene:1:7: error: expected '{' after block type 'Width', found '=' (keys belong inside a block)");
    EXPECT_EQ(parseError("Image Width"), "t.scene:1:7: error: expected '{' after block type 'Image', found 'Width'");
    EXPECT_EQ(parseError("Image"), "t.scene:1:6: error: expected '{' after block type 'Image', found end of file");
}

std::string nested(std::size_t depth) {
    std::string text;
    for (std::size_t i = 0; i < depth; ++i) text += "B {";
    for (std::size_t i = 0; i < depth; ++i) text += "}";
    return text;
}

TEST(Parser, NestingLimit) {
    EXPECT_NO_THROW(parseScene(nested(maxBlockDepth)));
    EXPECT_EQ(parseError(nested(maxBlockDepth + 1)), "t.scene:1:193: error: blocks nested more than 64 deep");
    // Far deeper than any stack would take with a recursive parser.
    EXPECT_EQ(parseError(nested(100000)), "t.scene:1:193: error: blocks nested more than 64 deep");
}

}  // namespace
}  // namespace raycast
