// A scene's buffers on the GPU (gpu/scene_buffers.h uploaded): one shader storage buffer per
// array, bound at the bindings src/gpu/shaders/ declare, and the mesh heap in pages.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/gl_context.h"
#include "gpu/gl_objects.h"
#include "gpu/scene_buffers.h"
#include "gpu/trace_program.h"

namespace raycast::gpu {

// What the trace kernel reports besides the picture (the header of the objects buffer).
struct KernelCounters {
    std::uint64_t rays = 0;
    std::uint32_t status = 0;  // STATUS_* bits of src/gpu/shaders/common.glsl
};
inline constexpr std::uint32_t statusBlobTerms = 1;  // STATUS_BLOB_TERMS

class GpuScene {
public:
    // Throws GpuError when an array exceeds one buffer's reach or the heap needs more pages than
    // the device binds. `maxPageBytes` > 0 lowers the page size (tests).
    GpuScene(const SceneBuffers& buffers, const DeviceLimits& limits, std::int64_t maxPageBytes);

    void bind() const;
    const HeapPaging& paging() const { return paging_; }
    void resetCounters() const;
    KernelCounters readCounters() const;

private:
    Buffer objects_, shapeData_, materials_, lights_, sceneNodes_, sceneRefs_, blobTerms_, blobNodes_, texels_;
    BufferTexture texelTexture_;  // the image maps' texels, at texture unit 0
    std::vector<Buffer> pages_;
    HeapPaging paging_;
};

}  // namespace raycast::gpu
