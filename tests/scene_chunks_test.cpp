// The scene text read on several threads (scene/scene_chunks.h) against one thread's reading:
// the same Scene, or the same first error (message, line and column), for random and
// adversarial texts cut into chunks of a few hundred bytes, so that blocks, comments and errors
// fall across chunk borders.
#include <cstring>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "error_text.h"
#include "scene/build.h"
#include "scene/lexer.h"
#include "scene/memory_budget.h"

namespace raycast {
namespace {

template <class T>
std::string bytesOf(const std::vector<T>& values) {
    if constexpr (std::is_trivially_copyable_v<T>) {
        std::string bytes(values.size() * sizeof(T), '\0');
        if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
        return bytes;
    } else {
        return fmt::format("{} values", values.size());
    }
}

// Everything the chunked reading makes (objects, shapes, transforms, material ids and the
// blocks left to the builder), written out so that two scenes compare as strings.
std::string describe(const Scene& scene) {
    std::string out = fmt::format("image {} {} {} {}\ncamera {} {} {}\n", scene.image.width, scene.image.height,
                                  scene.image.samples, scene.image.maxDepth, scene.camera.position.x,
                                  scene.camera.lookAt.z, scene.camera.fovY);
    for (const Light& light : scene.lights) out += fmt::format("light {} {}\n", light.position.x, light.intensity.x);
    for (const Material& m : scene.materials) out += fmt::format("material {} {}\n", m.id, m.diffuse.x);
    for (const Object& o : scene.objects)
        out += fmt::format("object {} {} {} {}\n", static_cast<int>(o.shape.kind), o.shape.index, o.material, o.transform);
    out += fmt::format("transforms {}\n", scene.transforms.size());
    out += bytesOf(scene.transforms);
    forEachShapeType([&]<class Shape>(std::type_identity<Shape>) {
        out += fmt::format("{} {}\n", ShapeTraits<Shape>::name, scene.of<Shape>().size());
        out += bytesOf(scene.of<Shape>());
    });
    return out;
}

std::string read(std::string_view text, int threads, std::size_t chunkBytes) {
    MemoryBudget memory(std::uint64_t{1} << 40);
    std::string  result = errorText([&] {
        const Scene scene = buildScene(text, "t.scene", ".", memory, threads, chunkBytes);
        throw Error(describe(scene));  // errorText gives what an Error says
    });
    return result + fmt::format("\nestimate {}", memory.estimate());
}

// One thread against 2, 3 and 4 threads at several chunk sizes.
void expectSameReading(const std::string& text, bool valid = false) {
    const std::string one = read(text, 1, sceneChunkBytes);
    if (valid) {
        ASSERT_EQ(one.find("t.scene:"), std::string::npos) << one << "\n" << text;
    }
    for (int threads : {2, 3, 4})
        for (std::size_t chunkBytes : {40, 97, 256, 1000}) {
            const std::string many = read(text, threads, chunkBytes);
            ASSERT_EQ(one, many) << threads << " threads, chunks of " << chunkBytes << " bytes, text:\n" << text;
        }
}

// A random scene text of the kinds an export writes and of the kinds that defeat chunk starts:
// blocks over several lines with unindented keys, comments (some of them holding block-like
// text, some non-ASCII), CSG blocks, materials before and after the objects that use them,
// several blocks on one line, and, when `errors`, a few mistakes at random places.
std::string randomScene(std::mt19937& rng, int blocks, int errors) {
    auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
    auto number = [&] { return fmt::format("{:.3f}", std::uniform_real_distribution<double>(-9, 9)(rng)); };
    std::vector<std::string> parts;
    parts.push_back("// a random scene\nImage { Width = 64; Height = 48; }\nCamera { Position = 0, 0, -20; LookAt = 0, 0, 0; }\n");
    for (int i = 0; i < blocks; ++i) {
        const std::string material = pick(4) == 0 ? "" : fmt::format(" Material.Id = {};", pick(5));
        const std::string place = pick(6) == 0 ? fmt::format(" Translate = {}, 0, 1;", number()) : pick(8) == 0 ? " Scale = 2;" : "";
        switch (pick(14)) {
            case 0:
                parts.push_back(fmt::format("Material {{ Id = {}; Diffuse = 0.{}, 0.5, 0.5; }}\n", 100 + i, pick(9)));
                break;
            case 1: parts.push_back(fmt::format("Light {{ Position = {}, 5, -5; }}\n", number())); break;
            case 2:  // a block over several lines, its keys unindented: lines that look like block starts
                parts.push_back(fmt::format("Sphere {{\nCenter = {}, {}, {};\nRadius = 0.5;{}\n}}\n", number(), number(),
                                            number(), material));
                break;
            case 3:
                parts.push_back(fmt::format("Box {{ Min = -1, -1, -1; Max = 1, 1, {}; {}{} }}\n", pick(5) + 1, material, place));
                break;
            case 4:
                parts.push_back(fmt::format("Difference {{\n  Box {{ Min = -1, -1, -1; Max = 1, 1, 1; }}\nSphere {{ Center = 0, 0, 0; "
                                            "Radius = 1.2; }}\n{}\n}}\n", material));
                break;
            case 5: parts.push_back("# Sphere { Center = 1, 2, 3; Radius = 1; } in a comment, é\n"); break;
            case 6:
                parts.push_back(fmt::format("Sphere {{ Center = {}, {}, 0; Radius = 0.25;{} }} Cylinder {{ Start = 0, 0, 0; End = 0, 1, 0; "
                                            "Radius = 0.1;{} }}\n", number(), number(), material, place));
                break;
            case 7: parts.push_back(fmt::format("Plane {{ Normal = 0, 1, 0; Distance = {};{} }}\n", pick(3), material)); break;
            default:
                parts.push_back(fmt::format("Sphere {{ Center = {}, {}, {}; Radius = 0.{};{}{} }}\n", number(), number(), number(),
                                            pick(9) + 1, material, place));
        }
    }
    static const char* mistakes[] = {
        "Sphere { Center = 1, 2; Radius = 1; }\n",        // a vector too short
        "Sphere { Center = 1, 2, 3; Radius = 1; Colour = 1; }\n",  // an unknown key
        "Sphree { Center = 1, 2, 3; }\n",                  // an unknown block type
        "Sphere { Center = 1, 2, 3; Radius = 1e; }\n",     // a malformed number
        "Box { Min = 0, 0, 0; Max = 1, 1, 1 }\n",          // no ';'
        "}\n",                                             // a stray brace
        "Sphere { Center = 0, 0, 0; Radius = 1; \n",       // never closed: swallows what follows
        "Image { Width = 10; }\n",                         // a second Image block
        "Sphere { Center = 0, 0, 0; Radius = 1; Material.Id = 77; }\n",  // a material never defined
        "Material { Id = 0; }\nMaterial { Id = 0; }\n",    // an id given twice
    };
    for (int e = 0; e < errors; ++e)
        parts.insert(parts.begin() + 1 + pick(static_cast<int>(parts.size())), mistakes[pick(std::size(mistakes))]);
    // The materials every object names, somewhere (also after their users).
    for (int id = 0; id < 5; ++id)
        parts.insert(parts.begin() + 1 + pick(static_cast<int>(parts.size())),
                     fmt::format("Material {{ Id = {}; Diffuse = 0.{}, 0.2, 0.2; }}\n", id + 10 * (errors > 0 && pick(20) == 0), id));
    std::string text;
    for (const std::string& part : parts) text += part;
    return text;
}

TEST(SceneChunks, RandomScenesReadAsOneThreadReadsThem) {
    std::mt19937 rng(20);
    for (int round = 0; round < 60; ++round) expectSameReading(randomScene(rng, 20 + round * 4, 0), true);
}

TEST(SceneChunks, FirstErrorInFileOrder) {
    std::mt19937 rng(2012);
    for (int round = 0; round < 80; ++round) expectSameReading(randomScene(rng, 30 + round * 3, 1 + round % 4));
}

// Texts built to put chunk starts inside blocks, comments and strings, and errors right at
// and after chunk borders.
TEST(SceneChunks, AdversarialTexts) {
    std::string lines;
    for (int i = 0; i < 200; ++i) lines += fmt::format("Sphere {{ Center = {}, 0, 0; Radius = 0.5; Material.Id = 0; }}\n", i);
    // One giant CSG block: every chunk start lies inside it.
    std::string csg = "Material { Id = 0; }\nUnion {\n";
    for (int i = 0; i < 100; ++i) csg += fmt::format("Sphere {{ Center = {}, 0, 0; Radius = 0.5; }}\n", i);
    csg += "Material.Id = 0;\n}\n" + lines;
    expectSameReading(csg);
    // An error in the last line, the first, and in every line after the middle.
    expectSameReading("Material { Id = 0; }\n" + lines + "Sphere { Radius = x; }\n");
    expectSameReading("Sphere { Radius = ; }\n" + lines);
    std::string late = "Material { Id = 0; }\n" + lines;
    for (int i = 0; i < 100; ++i) late += fmt::format("Sphere {{ Center = {}, 0, 0; Radius = -1; }}\n", i);
    expectSameReading(late);
    // Materials defined only at the end, one never; a block never closed.
    expectSameReading(lines + "Material { Id = 0; }\n");
    expectSameReading(lines + "Sphere { Radius = 1; Material.Id = 3; }\n" + lines + "Material { Id = 0; }\n");
    expectSameReading("Material { Id = 0; }\n" + lines + "Sphere { Radius = 1;\n" + lines);
    // Windows line ends, a byte order mark, blank and comment lines, several blocks on a line.
    std::string crlf = "\xEF\xBB\xBFMaterial { Id = 0; }\r\n";
    for (int i = 0; i < 150; ++i)
        crlf += fmt::format("Sphere {{ Center = {}, 0, 0; Radius = 0.5; }}\r\n\r\n// ü\r\nBox {{ Min = 0, 0, 0; Max = 1, 1, 1; }} "
                            "Sphere {{ Center = 0, {}, 0; Radius = 0.1; }}\r\n", i, i);
    expectSameReading(crlf);
    expectSameReading(crlf + "Box { Min = 0, 0, 0; Max = 1, 1, 1; Radius = 2; }\r\n");
}

// The lexer's jump (Lexer::seek, which the chunks' readers start with) gives every token the
// position that reading the text from its start gives it, non-ASCII strings and comments
// before it on its line included.
TEST(SceneChunks, LexerSeekGivesTheSamePositions) {
    const std::string text =
        "\xEF\xBB\xBFImage { Width = 3; } # é comment\n"
        "Material { Id = 1; DiffuseMap = \"ünïcödé.png\"; Diffuse = 1, 2, 3; }\n"
        "  Sphere { Center = 1, 2, 3; } // ß\n\n\tBox { Min = 0, 0, 0; }\n";
    const std::vector<Token> tokens = tokenize(text, "t.scene");
    Lexer        whole(text, "t.scene");
    std::vector<std::size_t> offsets;
    for (std::size_t i = 0; i + 1 < tokens.size(); ++i) {
        whole.next();
        offsets.push_back(whole.tokenOffset());
    }
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        Lexer jumped(text, "t.scene");
        jumped.seek(offsets[i], tokens[i].pos.line);
        for (std::size_t j = i; j < tokens.size(); ++j) {
            const Token token = jumped.next();
            ASSERT_EQ(token.pos.line, tokens[j].pos.line) << i << " " << j;
            ASSERT_EQ(token.pos.column, tokens[j].pos.column) << i << " " << j;
            ASSERT_EQ(token.text, tokens[j].text);
        }
    }
}

}  // namespace
}  // namespace raycast
