// The scene as the GPU reads it: flat arrays laid out once from the validated Scene and its
// acceleration structures, in the std430 layouts that src/gpu/shaders/common.glsl and the files
// beside it declare. Plain CPU data, so that the layout is tested without a GPU; GpuScene
// (gpu/gpu_scene.h) uploads it.
//
// Small things (objects, shape records, materials, lights, the scene's BVH, blob terms and their
// BVH) are one buffer each. Meshes (their 8-wide BVH nodes, triangle packs, vertex normals) live
// in one array of 16-byte words, the mesh heap, which is split into pages of at most one
// buffer's reach (GL_MAX_SHADER_STORAGE_BLOCK_SIZE), so that a mesh larger than one buffer is
// split, not refused. The heap is a list of views of the meshes' own arrays: nothing is copied
// until the upload.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "accel/scene_accel.h"

namespace raycast::gpu {

struct GpuObject {
    std::uint32_t kind;      // ShapeKind
    std::uint32_t record;    // first vec4 of the shape's record in shapeData
    std::uint32_t material;  // index into materials
    std::uint32_t unused = 0;
};

struct GpuMaterial {
    float diffuse[3], shininess;
    float ambient[3], reflection;
    float specular[3], ior;
    float transmission[3], fresnel;      // fresnel: 1 when the Fresnel equations split the weights
    float absorption[3], checker;        // checker: 1 for Pattern = Checker
    float diffuse2[3], patternScale;
    std::uint32_t mapTexel;              // the DiffuseMap's first texel in SceneBuffers::texels, Material::noMap for none
    float mapScale;
    std::uint32_t mapWidth, mapHeight;   // its size in pixels
};

struct GpuLight {
    float position[3], kind;  // kind 0: point, 1: directional
    float direction[3], radius;
    float intensity[3], samples;
};

// One blob term slot (group * 4 + lane of the CPU's BlobTermGroup), four vec4s.
struct GpuBlobTerm {
    float centre[3], cutoff;    // cutoff -inf: an unused lane, which no ray meets
    float falloff[3], core;     // k = 1 / (2 sigma^2) per axis; core: ln(a / T) (<= 0: none)
    float strength, inverseK, unused0, unused1;
    float colour[3], unused2;   // ByElement colour; negative: the material's
};

// Every array of the mesh heap starts at a multiple of this many 16-byte words: a multiple of a
// node's 16 and a pack's 20 words, and of 3 scalars (a triangle's indices, a normal) times 4, so
// that pages holding a multiple of it split no record.
inline constexpr std::size_t heapAlignWords = 240;

// A stretch of the mesh heap: `bytes` bytes from `data`, which stay owned by the scene, or zeros
// when `data` is null.
struct HeapSegment {
    const void* data;
    std::size_t bytes;  // a multiple of 16
};

struct SceneBuffers {
    std::vector<GpuObject> objects;
    std::vector<std::array<float, 4>> shapeData;
    std::vector<GpuMaterial> materials;
    std::vector<GpuLight> lights;
    std::vector<BvhNode> sceneNodes;    // the scene's BVH, primitives resolved to objects in sceneRefs
    std::vector<std::uint32_t> sceneRefs;
    std::uint32_t unboundedFirst = 0;   // the unbounded objects follow the BVH's entries in sceneRefs
    std::uint32_t unboundedCount = 0;
    int sceneDepth = 0;                 // levels of the scene's BVH (the traversal's stack)

    std::vector<GpuBlobTerm> blobTerms;
    std::vector<WideNode> blobNodes;
    int blobDepth = 0;                  // the deepest blob BVH's levels
    int blobOverlap = 0;                // the most terms whose supports hold one term's centre

    std::vector<HeapSegment> meshHeap;  // in order; word offsets in the mesh records
    std::deque<std::array<std::uint8_t, 16>> heapTails;  // last part words of arrays, padded (stable addresses)
    std::size_t meshHeapWords = 0;
    int meshDepth = 0;                  // the deepest mesh BVH's levels

    std::vector<std::uint32_t> implicitObjects;  // objects of kind Implicit, in program order

    std::vector<std::array<float, 4>> texels;  // the DiffuseMap images, linear rgb, rows from the top, one after another

    bool transmissive = false;  // a material has Transmission: the kernel refracts, shadow rays pass glass
    bool discLights = false;    // a light has a Radius
    int maxDepth = 0;           // Image.MaxDepth: the refracted rays waiting at once (transmissive scenes)

    bool has(ShapeKind kind) const { return (kinds >> static_cast<int>(kind)) & 1u; }
    std::uint32_t kinds = 0;  // bit k: the scene holds an object of ShapeKind k
};

// Lays out `accel`'s scene. Throws GpuError when a count exceeds what 32-bit offsets address.
SceneBuffers layOutScene(const SceneAccel& accel);

}  // namespace raycast::gpu
