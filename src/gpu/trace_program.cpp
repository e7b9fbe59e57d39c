#include "gpu/trace_program.h"

#include <algorithm>

#include <fmt/format.h>

#include "geometry/blob.h"
#include "geometry/implicit.h"
#include "gpu/shader_sources.h"

namespace raycast::gpu {
namespace {

ShaderPiece file(const char* name) { return {name, std::string(shaderSource(name))}; }

// GL 4.5's GLSL; the kinds' numbers are the C++ enum's, so the two cannot drift apart.
std::string header(const SceneBuffers& b, const HeapPaging& paging) {
    std::string h = "#version 450 core\n";
    const struct { const char* name; ShapeKind kind; } kinds[] = {
        {"PLANE", ShapeKind::Plane},     {"SPHERE", ShapeKind::Sphere}, {"CYLINDER", ShapeKind::Cylinder},
        {"TRIANGLE", ShapeKind::Triangle}, {"QUADRIC", ShapeKind::Quadric}, {"BLOB", ShapeKind::Blob},
        {"IMPLICIT", ShapeKind::Implicit}, {"MESH", ShapeKind::Mesh}};
    for (const auto& k : kinds) {
        h += fmt::format("#define KIND_{} {}u\n", k.name, static_cast<int>(k.kind));
        h += fmt::format("#define HAS_{} {}\n", k.name, b.has(k.kind) ? 1 : 0);
    }
    // The traversals' stacks hold one entry per level (the mesh's and blob's: one per wide level,
    // src/gpu/shaders/wide_bvh.glsl), rounded up to a multiple of 8, so that scenes alike compile
    // to the same source and share the driver's shader cache.
    const auto stack = [](int depth) { return (depth + 1 + 7) / 8 * 8; };
    h += fmt::format("#define SCENE_STACK {}\n", stack(b.sceneDepth));
    h += fmt::format("#define MESH_STACK {}\n", stack(b.meshDepth));
    h += fmt::format("#define BLOB_STACK {}\n", stack(b.blobDepth));
    h += fmt::format("#define MESH_PAGES {}\n#define MESH_PAGE_WORDS {}u\n", paging.pages, paging.pageWords);
    h += fmt::format("#define GROUP_WIDTH {}\n#define GROUP_HEIGHT {}\n", groupWidth, groupHeight);
    // The CPU's root-finding resolutions, relative to the surface's size (geometry/blob.h, implicit.h).
    h += fmt::format("#define BLOB_MIN_WIDTH {:e}\n#define BLOB_TOLERANCE {:e}\n", blobMinWidth, blobTolerance);
    h += fmt::format("#define IMPLICIT_MIN_WIDTH {:e}\n#define IMPLICIT_TOLERANCE {:e}\n", implicitMinWidth, implicitTolerance);
    h += fmt::format("#define BLOB_TERMS {}\n", blobTermsPerWindow(b.blobOverlap));
    // Glass: a stack of the refracted rays waiting, one per level of the ray tree (shading.glsl).
    h += fmt::format("#define HAS_TRANSMISSION {}\n#define RAY_STACK {}\n", b.transmissive ? 1 : 0,
                     b.transmissive ? std::max(1, stack(b.maxDepth - 1)) : 1);
    h += fmt::format("#define HAS_DISC_LIGHTS {}\n", b.discLights ? 1 : 0);
    return h;
}

}  // namespace

int blobTermsPerWindow(int overlap) { return std::clamp((overlap * 3 / 2 + 7) / 8 * 8, 16, 256); }

std::vector<ShaderPiece> traceProgramPieces(const SceneBuffers& b, const HeapPaging& paging, const std::string& implicitGlsl) {
    std::vector<ShaderPiece> pieces{{"defines", header(b, paging)}, file("common.glsl"), file("sampler.glsl"),
                                    file("shapes.glsl")};
    if (b.has(ShapeKind::Mesh) || b.has(ShapeKind::Blob)) pieces.push_back(file("wide_bvh.glsl"));
    if (b.has(ShapeKind::Mesh)) pieces.push_back(file("mesh.glsl"));
    if (b.has(ShapeKind::Blob) || b.has(ShapeKind::Implicit)) pieces.push_back(file("interval.glsl"));
    // Each root-finding user: its function along the ray (which defines the RI_* names), the root
    // isolation instantiated for it, then its intersection.
    if (b.has(ShapeKind::Blob))
        for (const char* name : {"blob_field.glsl", "root_isolation.glsl", "blob.glsl"}) pieces.push_back(file(name));
    if (b.has(ShapeKind::Implicit)) {
        pieces.push_back({"generated implicit functions", implicitGlsl});
        for (const char* name : {"implicit_field.glsl", "root_isolation.glsl", "implicit.glsl"}) pieces.push_back(file(name));
    }
    for (const char* name : {"objects.glsl", "scene_bvh.glsl", "shading.glsl", "trace.glsl"}) pieces.push_back(file(name));
    return pieces;
}

std::vector<ShaderPiece> resolveProgramPieces() { return {{"defines", "#version 450 core\n"}, file("resolve.glsl")}; }

}  // namespace raycast::gpu
