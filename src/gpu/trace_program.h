// The trace kernel for one scene: the GLSL files of src/gpu/shaders/ assembled in dependency
// order behind a header of defines (the surface kinds the scene holds, its BVHs' depths, how its
// mesh heap is paged) and the GLSL generated for its Implicit surfaces, then compiled. Kinds the
// scene lacks are compiled out, so a scene of spheres pays neither compile time nor registers for
// meshes.
#pragma once

#include <cstdint>
#include <string>

#include "gpu/gl_objects.h"
#include "gpu/scene_buffers.h"

namespace raycast::gpu {

inline constexpr int groupWidth = 8, groupHeight = 8;  // pixels per work group: 64 invocations
inline constexpr int maxMeshPages = 8;                   // shader storage bindings 8 to 15
// Blob terms one window of a ray holds (src/gpu/shaders/blob_field.glsl): half as many again as
// the most supports that hold one term's centre (SceneBuffers::blobOverlap), in multiples of 8,
// from 16 to 256. More overlapping at one point of a ray is beyond the GPU renderer's limits.
int blobTermsPerWindow(int overlap);

// How the mesh heap is split into buffers: word w is word w % pageWords of page w / pageWords.
// Pages hold a multiple of heapAlignWords, at which every array of the heap starts, so that no
// node or pack straddles two pages (src/gpu/shaders/mesh.glsl).
struct HeapPaging {
    int pages = 0;               // buffers holding the heap (0: no mesh)
    std::uint32_t pageWords = 0;
};
inline constexpr int firstMeshPageBinding = 8;

// The pieces of the trace program, for Program's compute stage; `implicitGlsl` is the generated
// code for the scene's Implicit surfaces ("" when it has none).
std::vector<ShaderPiece> traceProgramPieces(const SceneBuffers& buffers, const HeapPaging& paging,
                                            const std::string& implicitGlsl);

// The resolve kernel (film sums to 8-bit codes).
std::vector<ShaderPiece> resolveProgramPieces();

}  // namespace raycast::gpu
