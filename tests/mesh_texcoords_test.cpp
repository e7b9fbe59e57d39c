// Texture coordinates of meshes (OBJ vt, PLY u v / s t) and image maps in every format the
// project writes: a textured quad rendered, its pixels against the bilinear map computed here by
// hand; the loaders' vertices and errors; a mesh without texture coordinates keeps none.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/core.h>
#include <unistd.h>

#include "core/srgb_curve.h"
#include "error_text.h"
#include "image/write_image.h"
#include "render/camera.h"
#include "scene/load_mesh.h"
#include "render_scene.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

// The quad [0, 2] x [0, 2] at z = 0, facing -z, its texture coordinates half its x and y: the
// image's pixel centres (u, v = 0.25 or 0.75) lie at x, y = 0.5 and 1.5.
const char* const quadObj =
    "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "f 1/1 4/4 3/3 2/2\n";
const char* const quadPlyAscii =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "property float u\nproperty float v\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0 0 0\n2 0 0 1 0\n2 2 0 1 1\n0 2 0 0 1\n4 0 3 2 1\n";

// 2 x 2 pixels, rows from the top: red, green / blue, white, at half intensity.
const Colour texels[4] = {{0.5, 0, 0}, {0, 0.5, 0}, {0, 0, 0.5}, {0.5, 0.5, 0.5}};

class MeshTexcoords : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / fmt::format("raycast_mesh_texcoords_test_{}", ::getpid());
        fs::create_directories(dir_);
        Image image(2, 2);
        for (int i = 0; i < 4; ++i) image.set(i % 2, i / 2, texels[i]);
        for (const char* name : {"map.png", "map.tga", "map.ppm"}) writeImage(image, (dir_ / name).string());
        write("quad.obj", quadObj);
        write("quad.ply", quadPlyAscii);
    }
    void TearDown() override { fs::remove_all(dir_); }

    void write(const std::string& name, const std::string& bytes) const {
        std::ofstream(dir_ / name, std::ios::binary) << bytes;
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    // The quad seen straight on, lit along the view: each pixel is the diffuse colour.
    Scene quadScene(const std::string& mesh, const std::string& map = "map.png") const {
        return loadSceneText(fmt::format("Image {{ Width = 40; Height = 40; Samples = 1; }}\n"
                                         "Camera {{ Position = 1, 1, -4; LookAt = 1, 1, 0; FieldOfView = 30; }}\n"
                                         "Light {{ Direction = 0, 0, 1; Intensity = 1, 1, 1; }}\n"
                                         "Material {{ Id = 1; Diffuse = 1, 1, 1; DiffuseMap = \"{}\"; }}\n"
                                         "Mesh {{ File = \"{}\"; Material.Id = 1; }}\n",
                                         map, mesh),
                             "t.scene", dir_.string());
    }

    fs::path dir_;
};

// The texels through 8-bit sRGB and back, as the map holds them.
Colour decoded(const Colour& c) {
    auto channel = [](double v) { return linearFromSrgb(std::round(255 * srgbFromLinear(v)) / 255); };
    return {channel(c.x), channel(c.y), channel(c.z)};
}

// The map at the quad's point (x, y), inside the square of the four pixel centres (x, y in
// [0.5, 1.5]), where bilinear interpolation needs no repetition.
Colour expectedAt(double x, double y) {
    const double s = x - 0.5, t = 1.5 - y;  // from the top-left centre, 1 between centres
    return (1 - s) * (1 - t) * decoded(texels[0]) + s * (1 - t) * decoded(texels[1]) +
           (1 - s) * t * decoded(texels[2]) + s * t * decoded(texels[3]);
}

// Every pixel whose centre ray meets the quad inside its pixel centres' square has the map's
// colour there; returns how many were checked.
int checkPicture(const Scene& scene, const Image& picture) {
    const Camera camera(scene.camera, picture.width, picture.height);
    int checked = 0;
    for (int py = 0; py < picture.height; ++py)
        for (int px = 0; px < picture.width; ++px) {
            const Ray ray = camera.pixelCentreRay(py, px);
            const Vec3 p = ray.at(-ray.origin.z / ray.dir.z);
            if (p.x < 0.5 || p.x > 1.5 || p.y < 0.5 || p.y > 1.5) continue;
            const Colour want = expectedAt(p.x, p.y), got = picture.at(px, py);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-5) << "pixel " << px << ", " << py;
            ++checked;
        }
    return checked;
}

TEST_F(MeshTexcoords, ObjQuadShowsTheMapAtItsTextureCoordinates) {
    const Scene scene = quadScene("quad.obj");
    EXPECT_GT(checkPicture(scene, renderScene(scene, 2)), 100);
}

TEST_F(MeshTexcoords, PlyQuadWithUvOrStShowsTheMap) {
    const Scene ascii = quadScene("quad.ply");
    EXPECT_GT(checkPicture(ascii, renderScene(ascii, 2)), 100);

    // Binary, little-endian, with `s t` and a double x: the same quad.
    std::string ply =
        "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\nproperty float y\n"
        "property float z\nproperty float s\nproperty float t\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n";
    auto put = [&](const auto& value) { ply.append(reinterpret_cast<const char*>(&value), sizeof value); };
    const float corners[4][4] = {{0, 0, 0, 0}, {2, 0, 1, 0}, {2, 2, 1, 1}, {0, 2, 0, 1}};
    for (const auto& c : corners) {
        put(static_cast<double>(c[0]));
        put(c[1]), put(0.0f), put(c[2]), put(c[3]);
    }
    put(std::uint8_t{4});
    for (int i : {0, 3, 2, 1}) put(i);
    write("binary.ply", ply);
    const Scene binary = quadScene("binary.ply");
    EXPECT_GT(checkPicture(binary, renderScene(binary, 2)), 100);
}

TEST_F(MeshTexcoords, TgaAndPpmMapsReadAsThePngDoes) {
    for (const char* map : {"map.tga", "map.ppm"}) {
        const Scene scene = quadScene("quad.obj", map);
        EXPECT_GT(checkPicture(scene, renderScene(scene, 1)), 100) << map;
    }
    // A PPM of another maxval is scaled by it: code 15 of 15 is white.
    write("white.ppm", "P6\n# a comment\n1 1\n15\n\x0f\x0f\x0f");
    const Scene scene = quadScene("quad.obj", "white.ppm");
    const Image picture = renderScene(scene, 1);
    const Colour centre = picture.at(20, 20);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], 1.0, 1e-6);
}

TEST_F(MeshTexcoords, ThePictureIsTheSameOnOneAndTwoThreads) {
    const Scene scene = quadScene("quad.obj");
    EXPECT_TRUE(renderScene(scene, 1).rgb == renderScene(scene, 2).rgb);
}

TEST_F(MeshTexcoords, CornersNamingOtherTexcoordsMakeOtherVertices) {
    // Two triangles sharing positions 1 and 3, position 1 with other texture coordinates in each,
    // normals on every corner: each distinct (position, normal, texcoord) is one vertex.
    write("split.obj",
          "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 -1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0.5 0.5 0.25\n"
          "f 1/1/1 3/3/1 2/2/1\nf 1/4/1 4/4/1 3/3/1\n");
    const MeshGeometry mesh = loadMeshFile(path("split.obj"));
    ASSERT_EQ(mesh.positions.size(), 5u);  // position 1 with vt 1 and with vt 4
    ASSERT_EQ(mesh.texcoords.size(), 5u);
    ASSERT_EQ(mesh.normals.size(), 5u);
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        const std::uint32_t v = mesh.indices[i];
        const float expected[6][2] = {{0, 0}, {1, 1}, {1, 0}, {0.5, 0.5}, {0.5, 0.5}, {1, 1}};
        EXPECT_EQ(mesh.texcoords[v].u, expected[i][0]) << i;
        EXPECT_EQ(mesh.texcoords[v].v, expected[i][1]) << i;
    }
    EXPECT_NE(mesh.indices[0], mesh.indices[3]);  // position 1 with two texture coordinates: two vertices
}

TEST_F(MeshTexcoords, AMeshWithoutTexcoordsKeepsNone) {
    write("plain.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
    // vt in the file, but a corner without: the mesh is not textured (planar map) and is not split.
    write("partial.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nf 1/1 2/2 3/3\nf 1 3 4\n");
    write("plain.ply",
          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n");
    write("plain.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n");
    for (const char* name : {"plain.obj", "partial.obj", "plain.ply", "plain.off"}) {
        const MeshGeometry mesh = loadMeshFile(path(name));
        EXPECT_TRUE(mesh.texcoords.empty()) << name;
        EXPECT_EQ(mesh.texcoords.capacity(), 0u) << name;
    }
    EXPECT_EQ(loadMeshFile(path("partial.obj")).positions.size(), 4u);
}

TEST_F(MeshTexcoords, BadTexcoordsAreErrorsAtTheirLine) {
    const auto error = [&](const std::string& name, const std::string& text) {
        write(name, text);
        return errorText([&] { loadMeshFile(path(name)); });
    };
    EXPECT_EQ(error("range.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1 3/2\n"),
              path("range.obj") + ":5:1: error: texture coordinate index 2 is out of range (the file has 1 texture coordinates)");
    EXPECT_EQ(error("word.obj", "v 0 0 0\nvt 0 x\n"), path("word.obj") + ":2:1: error: expected one to three numbers after 'vt'");
    EXPECT_EQ(error("none.obj", "vt\n"), path("none.obj") + ":1:1: error: expected one to three numbers after 'vt'");
    EXPECT_EQ(error("inf.obj", "vt 1e39 0\n"),
              path("inf.obj") + ":1:1: error: texture coordinates must be finite float numbers, found 1e+39, 0");
    // Out of range but unused: a corner names none, so the mesh has no texture coordinates.
    EXPECT_NO_THROW(loadMeshFile((write("unused.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1/5 2 3\n"), path("unused.obj"))));
    const std::string ply = error("inf.ply",
                                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                  "property float z\nproperty double u\nproperty double v\nelement face 1\n"
                                  "property list uchar int vertex_indices\nend_header\n0 0 0 0 0\n1 0 0 nan 0\n1 1 0 0 0\n3 0 1 2\n");
    EXPECT_EQ(ply, path("inf.ply") + ":13:1: error: vertex 1: texture coordinates must be finite float numbers, found nan, 0");
}

TEST_F(MeshTexcoords, MissingOrUnreadableMapsAreErrorsNamingTheLineAndTheFile) {
    write("bad.tga", std::string("\0\0\2\0\0\0\0\0\0\0\0\0\4\0\4\0\x18\x20", 18));  // 4x4 pixels, none of them there
    write("bad.ppm", "P6\n4 4\n255\nabc");
    const auto error = [&](const std::string& file) {
        return errorText([&] {
            loadSceneText(fmt::format("Image {{ }}\nMaterial {{ Id = 1; DiffuseMap = \"{}\"; }}\n", file), "t.scene", dir_.string());
        });
    };
    for (const char* name : {"bad.tga", "bad.ppm"}) {
        const std::string text = error(name);
        EXPECT_TRUE(text.starts_with("t.scene:2:33: error: cannot read '" + path(name) + "': malformed TGA or PPM")) << text;
    }
    EXPECT_EQ(error("nope.tga"), fmt::format("t.scene:2:33: error: image file '{}' not found", path("nope.tga")));
    EXPECT_EQ(error("nope.ppm"), fmt::format("t.scene:2:33: error: image file '{}' not found", path("nope.ppm")));
}

}  // namespace
}  // namespace raycast
