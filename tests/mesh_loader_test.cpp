// Mesh files: OBJ, PLY (ASCII, binary little and big endian) and OFF versions of one mesh give the
// same triangles and the same pictures; malformed, truncated or corrupted files are errors that
// name the file and the line or byte, never crashes; Mesh blocks share and place their files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include <fmt/format.h>

#include "accel/scene_accel.h"
#include "mesh_fixtures.h"
#include "render/renderer.h"
#include "scene/load_mesh.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

class TempDir {
public:
    TempDir() {
        static int counter = 0;
        path_ = fs::temp_directory_path() / fmt::format("raycast-mesh-test-{}-{}", getpid(), counter++);
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    std::string write(const std::string& name, const std::string& bytes) const {
        const std::string file = (path_ / name).string();
        std::ofstream(file, std::ios::binary) << bytes;
        return file;
    }
    std::string path() const { return path_.string(); }

private:
    fs::path path_;
};

// The cube of mesh_fixtures.h as six quads (the loaders split them into the same fans).
const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};

std::string cubeObj() {
    std::string s = "# cube\no cube\n";
    for (const Float3& p : test::cube().positions) s += fmt::format("v {} {} {}\n", p.x, p.y, p.z);
    for (const auto& q : quads) s += fmt::format("f {} {} {} {}\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
    return s;
}

std::string cubeOff() {
    std::string s = "OFF\n# a cube\n8 6 12\n";
    for (const Float3& p : test::cube().positions) s += fmt::format("{} {} {}\n", p.x, p.y, p.z);
    for (const auto& q : quads) s += fmt::format("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
    return s;
}

std::string plyHeader(const std::string& format, int vertices, int faces) {
    return fmt::format("ply\nformat {} 1.0\ncomment a cube\nelement vertex {}\nproperty float x\nproperty float y\n"
                       "property float z\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
                       format, vertices, faces);
}

std::string cubePlyAscii() {
    std::string s = plyHeader("ascii", 8, 6);
    for (const Float3& p : test::cube().positions) s += fmt::format("{} {} {}\n", p.x, p.y, p.z);
    for (const auto& q : quads) s += fmt::format("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
    return s;
}

template <class T>
void put(std::string& s, T value, bool big) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if (big) std::reverse(b, b + sizeof(T));
    s.append(b, sizeof(T));
}

std::string cubePlyBinary(bool big) {
    std::string s = plyHeader(big ? "binary_big_endian" : "binary_little_endian", 8, 6);
    for (const Float3& p : test::cube().positions) {
        put(s, p.x, big);
        put(s, p.y, big);
        put(s, p.z, big);
    }
    for (const auto& q : quads) {
        put(s, static_cast<std::uint8_t>(4), big);
        for (int i : q) put(s, static_cast<std::int32_t>(i), big);
    }
    return s;
}

void expectSameGeometry(const MeshGeometry& a, const MeshGeometry& b) {
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (std::size_t i = 0; i < a.positions.size(); ++i) {
        EXPECT_EQ(a.positions[i].x, b.positions[i].x);
        EXPECT_EQ(a.positions[i].y, b.positions[i].y);
        EXPECT_EQ(a.positions[i].z, b.positions[i].z);
    }
    EXPECT_EQ(a.indices, b.indices);
}

TEST(MeshLoader, ObjPlyAndOffGiveTheSameTriangles) {
    TempDir dir;
    const MeshGeometry obj = loadMeshFile(dir.write("cube.obj", cubeObj()));
    EXPECT_EQ(obj.triangleCount(), 12u);
    EXPECT_TRUE(obj.normals.empty());
    for (const auto& [name, text] : {std::pair{"cube.off", cubeOff()}, {"cube.ply", cubePlyAscii()},
                                     {"le.ply", cubePlyBinary(false)}, {"be.PLY", cubePlyBinary(true)}}) {
        SCOPED_TRACE(name);
        expectSameGeometry(loadMeshFile(dir.write(name, text)), obj);
    }
}

TEST(MeshLoader, ReadsNormalsAndSkipsWhatItDoesNotUse) {
    TempDir dir;
    // PLY: an extra colour property, an element before the faces, a face property after the list.
    const MeshGeometry ply = loadMeshFile(dir.write("n.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
        "property uchar red\nproperty float nx\nproperty float ny\nproperty float nz\n"
        "element edge 1\nproperty int a\nproperty int b\n"
        "element face 1\nproperty list uchar uint vertex_index\nproperty uchar flags\nend_header\n"
        "0 0 0 255 0 0 1\n1 0 0 255 0 0 1\n0 1 0 255 0 0 1\n0 1\n3 0 1 2 7\n"));
    EXPECT_EQ(ply.triangleCount(), 1u);
    ASSERT_EQ(ply.normals.size(), 3u);
    EXPECT_EQ(ply.normals[2].z, 1.0f);
    // OBJ: one position with two normals becomes two vertices; negative indices count from the end.
    const MeshGeometry obj = loadMeshFile(dir.write("n.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 0 -1\nf 1//1 2//1 3//1\nf -3//-1 -1//-1 -2//-1\n"));
    EXPECT_EQ(obj.triangleCount(), 2u);
    EXPECT_EQ(obj.positions.size(), 6u);
    ASSERT_EQ(obj.normals.size(), 6u);
    EXPECT_EQ(obj.normals[5].z, -1.0f);
    // `vw` (skinning weights) is ignored, even with a joint id no int holds (tinyobjloader, the
    // parser before this one, converted it with undefined behaviour; found by fuzz_obj).
    const MeshGeometry weighted = loadMeshFile(dir.write("w.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\n  vw 0 99999999999999999999999999999999999990 -1\rvw\t1 5e15 0.5\nf 1 2 3\n"));
    EXPECT_EQ(weighted.triangleCount(), 1u);
    const MeshGeometry off = loadMeshFile(dir.write("n.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2 255 0 0\n"));
    ASSERT_EQ(off.normals.size(), 3u);
    EXPECT_EQ(off.indices, (MeshArray<std::uint32_t>{0, 1, 2}));
}

struct BadFile {
    const char* name;
    std::string text;
    std::string where;    // expected location in the message
    const char* problem;  // expected words
};

TEST(MeshLoader, MalformedFilesAreErrorsNamingFileAndPlace) {
    TempDir dir;
    std::string truncated = cubePlyBinary(false);
    truncated.resize(truncated.size() - 7);
    std::string nanBinary = cubePlyBinary(true);
    const std::size_t header = plyHeader("binary_big_endian", 8, 6).size();
    for (int k = 0; k < 4; ++k) nanBinary[header + 12 + k] = "\x7f\xc0\x00\x00"[k];  // vertex 1's x = NaN
    const BadFile cases[] = {
        {"missing.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", ":4:", "at least 3"},
        {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 9\n", ":5:", "out of range"},
        {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", ":2:", "finite"},
        {"text.obj", "v 0 zero 0\n", ":1:", "three numbers"},
        // Lines ending at a lone '\r' (old Mac files); "\r\n" is one end.
        {"missing-cr.obj", "v 0 0 0\rv 1 0 0\r\nv 0 1 0\rf 1 2\r", ":4:", "at least 3"},
        {"nan-cr.obj", "v 0 0 0\rv 1 0 0\rv 0 1 0\r\nv 0 0 nan\rf 1 2 3\rf 1 2 4\r", ":4:", "finite"},
        {"range-cr.obj", "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r\nf 1 2 9\r", ":5:", "out of range"},
        // Corners an atoi-based parser (tinyobjloader) would read as another vertex (atoi: 0 is
        // no index, 1.5 is 1, 4294967299 wraps to 3) or reject without a line.
        {"zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", ":4:", "nonzero integer indices, found '0'"},
        {"fraction.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 1.5\n", ":4:", "found '1.5'"},
        {"wraps.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4294967299\n", ":4:", "found '4294967299'"},
        {"slashes.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2/ 3\n", ":4:", "found '2/'"},
        {"fields.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2/1/1/1 3\n", ":4:", "found '2/1/1/1'"},
        {"missing.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", ":6:", "3 vertex indices"},
        {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", ":6:", "out of range"},
        {"nan.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", ":4:", "finite"},
        {"short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", ":4:", "end of file"},
        {"huge.off", "OFF\n3000000000 1 0\n", ":2:", "exceed"},
        {"missing.ply", plyHeader("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n", ":14:", "another number"},
        {"range.ply", plyHeader("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n", ":14:", "out of range"},
        {"nan.ply", plyHeader("ascii", 3, 1) + "0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n", ":12:", "finite"},
        {"truncated.ply", truncated, "byte offset", "truncated"},
        {"nanbinary.ply", nanBinary, fmt::format("byte offset {}", header + 12), "finite"},
        {"counts.ply", plyHeader("binary_little_endian", 1000000, 1000000), "byte offset", "truncated"},
        {"header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", ":4:", "end_header"},
        {"nothing.ply", "", ":1:", "not a PLY file"},
        {"cube.stl", "solid", "cube.stl", "unknown mesh file type"},
    };
    for (const BadFile& bad : cases) {
        SCOPED_TRACE(bad.name);
        const std::string file = dir.write(bad.name, bad.text);
        try {
            loadMeshFile(file);
            ADD_FAILURE() << "no error";
        } catch (const Error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(file), std::string::npos) << what;
            EXPECT_NE(what.find(bad.where), std::string::npos) << what;
            EXPECT_NE(what.find(bad.problem), std::string::npos) << what;
        }
    }
    EXPECT_THROW(loadMeshFile(dir.path() + "/absent.obj"), Error);
}

TEST(MeshLoader, EveryTruncationOfABinaryPlyIsAnError) {
    TempDir dir;
    for (bool big : {false, true}) {
        const std::string full = cubePlyBinary(big);
        for (std::size_t n = 0; n < full.size(); ++n)
            EXPECT_THROW(loadMeshFile(dir.write("t.ply", full.substr(0, n))), Error) << n;
    }
}

// A grid of n x n vertices over the unit square, two triangles per cell, as an OBJ text whose
// faces name their corners by relative indices (counted back from the last vertex so far) when
// `relative`, with normals (each vertex its own, named as v//vn) when `normals`, and its lines
// ended by `end`. Large grids span many of the loader's chunks (about 1 MiB each).
std::string gridObj(int n, bool relative, bool normals, const std::string& end) {
    std::string text;
    auto index = [&](int i, int j) {
        const int k = i * n + j + 1;
        return relative ? k - n * n - 1 : k;
    };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            text += fmt::format("v {} {} {}{}", i / double(n), j / double(n), (i * 7 + j * 3) % 11 / 50.0, end);
            if (normals) text += fmt::format("vn {} {} 1{}", i % 3 * 0.1, j % 5 * 0.1, end);
        }
    for (int i = 0; i + 1 < n; ++i)
        for (int j = 0; j + 1 < n; ++j) {
            const int c[4] = {index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)};
            if (normals) text += fmt::format("f {0}//{0} {1}//{1} {2}//{2} {3}//{3}{4}", c[0], c[1], c[2], c[3], end);
            else text += fmt::format("f {} {} {} {}{}", c[0], c[1], c[2], c[3], end);
        }
    return text;
}

// The parser reads large files in chunks on several threads: relative indices, normals, line
// numbers and "\r\n" ends must come out as if it had read the file in one piece.
TEST(MeshLoader, LargeObjFilesReadInChunksGiveTheWholeFilesMesh) {
    TempDir dir;
    constexpr int n = 220;  // 48,400 vertices, 96,138 triangles, 2 to 4 MiB of text
    for (bool normals : {false, true}) {
        SCOPED_TRACE(normals ? "normals" : "positions only");
        const std::string absolute = gridObj(n, false, normals, "\n");
        ASSERT_GT(absolute.size(), 2u << 20);
        const MeshGeometry a = loadMeshFile(dir.write("a.obj", absolute));
        ASSERT_EQ(a.triangleCount(), 2u * (n - 1) * (n - 1));
        ASSERT_EQ(a.positions.size(), std::size_t{n} * n);
        EXPECT_EQ(a.normals.size(), normals ? a.positions.size() : 0u);
        if (!normals) {  // smooth meshes number their vertices in the order the faces name them
            // Quad (i, j) is triangles 2k and 2k + 1, its first corner vertex i * n + j.
            const std::size_t last = a.triangleCount() - 2;
            EXPECT_EQ(a.indices[3 * last], static_cast<std::uint32_t>((n - 2) * n + n - 2)) << "no quad lost or moved";
            EXPECT_EQ(a.positions[n * n - 1].x, static_cast<float>((n - 1) / double(n)));
        }
        for (const std::string& end : {std::string("\n"), std::string("\r\n")}) {
            const MeshGeometry r = loadMeshFile(dir.write("r.obj", gridObj(n, true, normals, end)));
            expectSameGeometry(r, a);
            ASSERT_EQ(r.normals.size(), a.normals.size());
            for (std::size_t i = 0; i < a.normals.size(); ++i) EXPECT_EQ(r.normals[i].y, a.normals[i].y) << i;
        }
    }
    // Errors name the line where they are, however far into the file: a malformed statement
    // anywhere before an index out of range anywhere.
    const std::string grid = gridObj(n, false, false, "\r\n");
    const int lines = n * n + (n - 1) * (n - 1);
    for (const auto& [text, where, problem] :
         {std::tuple{grid + "f 1 2 999999\n", lines + 1, "out of range"},
          std::tuple{grid + "f 1 2 99999999\nv 1 2\n", lines + 2, "three numbers after 'v'"},
          std::tuple{"f 1 2 -99999999\n" + grid, 1, "vertex index -99999998 is out of range"},
          std::tuple{grid + "vn 0 0 z\n", lines + 1, "three numbers after 'vn'"}}) {
        try {
            loadMeshFile(dir.write("bad.obj", text));
            ADD_FAILURE() << "no error";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(fmt::format("bad.obj:{}:", where)), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
        }
    }
}

TEST(MeshLoader, CorruptedFilesLoadOrFailButNeverCrash) {
    TempDir dir;
    std::mt19937 rng(17);
    int errors = 0;
    for (const auto& [name, text] : {std::pair{"c.obj", cubeObj()}, {"c.off", cubeOff()}, {"c.ply", cubePlyAscii()},
                                     {"b.ply", cubePlyBinary(false)}}) {
        std::uniform_int_distribution<std::size_t> at(0, text.size() - 1);
        std::uniform_int_distribution<int> byte(0, 255);
        for (int trial = 0; trial < 300; ++trial) {
            std::string bad = text;
            for (int k = 0; k < 3; ++k) bad[at(rng)] = static_cast<char>(byte(rng));
            try {
                const MeshGeometry g = loadMeshFile(dir.write(name, bad));
                for (std::uint32_t i : g.indices) ASSERT_LT(i, g.positions.size());
            } catch (const Error&) {
                ++errors;
            }
        }
    }
    EXPECT_GT(errors, 100);
}

// A scene around one mesh file: camera, light and two Mesh blocks sharing it.
std::string meshScene(const std::string& file, const std::string& placement = "", bool second = true) {
    return fmt::format(R"(Image {{ Width = 64; Height = 48; }}
Camera {{ Position = 2.5, 3, -6; LookAt = 0, 0, 0; FieldOfView = 50; }}
Light {{ Position = -4, 6, -5; }}
Material {{ Id = 1; Diffuse = 0.9, 0.5, 0.2; Specular = 0.3, 0.3, 0.3; Reflection = 0.3; }}
Mesh {{ File = "{0}"; Material.Id = 1; {1} }}
{2})", file, placement, second ? fmt::format("Mesh {{ File = \"{}\"; Scale = 0.5; Rotate = 0, 45, 0; Translate = 2.5, 0, 0; }}\n", file) : "");
}

Image renderScene(const Scene& scene, Aov aov) {
    const SceneAccel accel(scene);
    RenderOptions options;
    options.aov = aov;
    options.threads = 2;
    return render(accel, options);
}

TEST(MeshScene, ObjPlyAndOffGiveIdenticalPictures) {
    TempDir dir;
    dir.write("cube.obj", cubeObj());
    dir.write("cube.ply", cubePlyBinary(true));
    dir.write("cube.off", cubeOff());
    std::vector<Image> pictures;
    for (const char* file : {"cube.obj", "cube.ply", "cube.off"}) {
        // Relative paths are relative to the scene file.
        const Scene scene = loadSceneFile(dir.write(fmt::format("{}.scene", file), meshScene(file)));
        ASSERT_EQ(scene.meshData.size(), 1u);  // both blocks share one copy
        ASSERT_EQ(scene.meshes.size(), 2u);
        for (Aov aov : {Aov::Colour, Aov::Depth, Aov::Normal}) pictures.push_back(renderScene(scene, aov));
    }
    double lit = 0;
    for (float c : pictures[0].rgb) lit += c;
    EXPECT_GT(lit, 100);  // the cube is in the picture
    for (std::size_t i = 3; i < pictures.size(); ++i) EXPECT_TRUE(pictures[i].rgb == pictures[i % 3].rgb) << i;
}

TEST(MeshScene, InstancesMatchTheTransformedFile) {
    TempDir dir;
    const MeshGeometry sphere = test::icosphere(3);
    const Affine m = scaleRotateTranslate({1.5, 0.7, 1.2}, {20, 40, 60}, {0.3, -0.2, 0.5});
    std::string original = "", moved = "";
    for (const Float3& p : sphere.positions) {
        const Vec3 q = m.point({p.x, p.y, p.z});
        original += fmt::format("v {} {} {}\n", p.x, p.y, p.z);
        moved += fmt::format("v {} {} {}\n", q.x, q.y, q.z);
    }
    for (std::size_t f = 0; f < sphere.indices.size(); f += 3) {
        const std::string face = fmt::format("f {} {} {}\n", sphere.indices[f] + 1, sphere.indices[f + 1] + 1, sphere.indices[f + 2] + 1);
        original += face;
        moved += face;
    }
    dir.write("sphere.obj", original);
    dir.write("moved.obj", moved);
    const Scene a = loadSceneFile(dir.write("a.scene", meshScene("sphere.obj", "Scale = 1.5, 0.7, 1.2; Rotate = 20, 40, 60; Translate = 0.3, -0.2, 0.5;", false)));
    const Scene b = loadSceneFile(dir.write("b.scene", meshScene("moved.obj", "", false)));
    for (Aov aov : {Aov::Depth, Aov::Normal, Aov::Colour}) {
        const Image ia = renderScene(a, aov), ib = renderScene(b, aov);
        int differ = 0;
        for (std::size_t i = 0; i < ia.rgb.size(); ++i) differ += std::fabs(ia.rgb[i] - ib.rgb[i]) > 1e-3f;
        EXPECT_LE(differ, 3) << "aov " << static_cast<int>(aov);  // a silhouette pixel may round either way
    }
}

TEST(MeshScene, MeshBlockErrors) {
    TempDir dir;
    dir.write("cube.obj", cubeObj());
    dir.write("bad.obj", "v 0 0 0\nf 1 2 3\n");
    const auto error = [&](const std::string& block) {
        try {
            loadSceneFile(dir.write("e.scene", block));
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error("Mesh { Scale = 2; }").find("missing required key 'File'"), std::string::npos);
    EXPECT_NE(error("\nMesh { File = \"absent.obj\"; }").find("e.scene:2:"), std::string::npos);
    EXPECT_NE(error("Mesh { File = \"cube.obj\"; Scale = 0; }").find("'Scale' must not be zero"), std::string::npos);
    EXPECT_NE(error("Mesh { File = \"bad.obj\"; }").find("bad.obj:2:"), std::string::npos);
    EXPECT_NE(error("Mesh { File = \"cube.obj\"; Scael = 2; }").find("did you mean 'Scale'"), std::string::npos);
}

}  // namespace
}  // namespace raycast
