#include "gpu/gpu_scene.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include <fmt/format.h>

#include "gpu/gl_debug.h"

namespace raycast::gpu {
namespace {

constexpr std::size_t counterBytes = 16;  // rayCountLow, rayCountHigh, status, unused

double mebibytes(std::int64_t bytes) { return static_cast<double>(bytes) / (1 << 20); }

// An array as one buffer of at least 16 bytes (an empty binding is an error in GL).
template <class T>
Buffer arrayBuffer(const std::vector<T>& data, const DeviceLimits& limits, const char* what) {
    const std::size_t bytes = data.size() * sizeof(T);
    if (static_cast<std::int64_t>(bytes) > limits.maxStorageBlockBytes)
        throw GpuError(fmt::format("the scene exceeds this GPU's limits: its {} need {:.1f} MiB, one buffer holds {:.1f} MiB",
                                   what, mebibytes(static_cast<std::int64_t>(bytes)), mebibytes(limits.maxStorageBlockBytes)));
    if (bytes == 0) {
        const std::uint8_t zeros[16] = {};
        return Buffer(sizeof zeros, zeros, 0, what);
    }
    return Buffer(bytes, data.data(), 0, what);
}

}  // namespace

GpuScene::GpuScene(const SceneBuffers& b, const DeviceLimits& limits, std::int64_t maxPageBytes) {
    {
        std::vector<std::uint8_t> bytes(counterBytes + b.objects.size() * sizeof(GpuObject), 0);
        if (!b.objects.empty()) std::memcpy(bytes.data() + counterBytes, b.objects.data(), b.objects.size() * sizeof(GpuObject));
        if (static_cast<std::int64_t>(bytes.size()) > limits.maxStorageBlockBytes)
            throw GpuError("the scene exceeds this GPU's limits: its objects do not fit one buffer");
        objects_ = Buffer(bytes.size(), bytes.data(), GL_DYNAMIC_STORAGE_BIT, "the scene's objects");
    }
    shapeData_ = arrayBuffer(b.shapeData, limits, "shape records");
    materials_ = arrayBuffer(b.materials, limits, "materials");
    lights_ = arrayBuffer(b.lights, limits, "lights");
    sceneNodes_ = arrayBuffer(b.sceneNodes, limits, "scene BVH nodes");
    sceneRefs_ = arrayBuffer(b.sceneRefs, limits, "scene references");
    blobTerms_ = arrayBuffer(b.blobTerms, limits, "blob terms");
    blobNodes_ = arrayBuffer(b.blobNodes, limits, "blob BVH nodes");
    if (static_cast<std::int64_t>(b.texels.size()) > limits.maxTextureBufferTexels)
        throw GpuError(fmt::format("the scene exceeds this GPU's limits: its image maps have {} pixels, a buffer texture holds {}",
                                   b.texels.size(), limits.maxTextureBufferTexels));
    texels_ = arrayBuffer(b.texels, limits, "image map texels");
    texelTexture_ = BufferTexture(texels_, GL_RGBA32F, "the image maps");

    if (b.meshHeapWords == 0) return;
    // Pages of a multiple of heapAlignWords words, within one buffer's reach.
    std::int64_t reach = limits.maxStorageBlockBytes;
    if (maxPageBytes > 0) reach = std::min(reach, maxPageBytes);
    const std::size_t pageWords = std::max<std::size_t>(static_cast<std::size_t>(reach / 16) / heapAlignWords, 1) * heapAlignWords;
    const std::size_t pages = (b.meshHeapWords + pageWords - 1) / pageWords;
    const int bindable = std::min(maxMeshPages, limits.maxComputeStorageBlocks - firstMeshPageBinding);
    if (pages > static_cast<std::size_t>(bindable))
        throw GpuError(fmt::format("the scene exceeds this GPU's limits: its meshes need {:.1f} MiB, {} buffers of {:.1f} MiB "
                                   "hold {:.1f} MiB",
                                   mebibytes(static_cast<std::int64_t>(b.meshHeapWords * 16)), bindable,
                                   mebibytes(static_cast<std::int64_t>(pageWords * 16)),
                                   mebibytes(static_cast<std::int64_t>(pageWords * 16) * bindable)));
    paging_ = {static_cast<int>(pages), static_cast<std::uint32_t>(pageWords)};
    std::size_t word = 0;  // where the segment being copied starts in the heap
    for (std::size_t p = 0; p < pages; ++p) {
        const std::size_t words = std::min(pageWords, b.meshHeapWords - p * pageWords);
        pages_.emplace_back(words * 16, nullptr, GL_DYNAMIC_STORAGE_BIT, "the meshes");
        const std::uint32_t zero = 0;
        glClearNamedBufferData(pages_.back().id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    }
    for (const HeapSegment& s : b.meshHeap) {
        std::size_t done = 0;  // bytes of the segment copied so far
        while (done < s.bytes) {
            const std::size_t at = word * 16 + done;
            const std::size_t page = at / (pageWords * 16), offset = at % (pageWords * 16);
            const std::size_t n = std::min(s.bytes - done, pageWords * 16 - offset);
            if (s.data)  // a gap stays as the buffer was cleared
                glNamedBufferSubData(pages_[page].id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(n),
                                     static_cast<const std::uint8_t*>(s.data) + done);
            done += n;
        }
        word += s.bytes / 16;
    }
    checkGl("uploading the meshes");
}

void GpuScene::bind() const {
    objects_.bindStorage(0);
    shapeData_.bindStorage(1);
    materials_.bindStorage(2);
    lights_.bindStorage(3);
    sceneNodes_.bindStorage(4);
    sceneRefs_.bindStorage(5);
    blobTerms_.bindStorage(6);
    blobNodes_.bindStorage(7);
    texelTexture_.bind(0);
    for (std::size_t p = 0; p < pages_.size(); ++p) pages_[p].bindStorage(firstMeshPageBinding + static_cast<GLuint>(p));
}

void GpuScene::resetCounters() const {
    const std::uint32_t zeros[4] = {};
    glNamedBufferSubData(objects_.id(), 0, sizeof zeros, zeros);
}

KernelCounters GpuScene::readCounters() const {
    std::uint32_t words[4] = {};
    glGetNamedBufferSubData(objects_.id(), 0, sizeof words, words);
    return {std::uint64_t{words[1]} << 32 | words[0], words[2]};
}

}  // namespace raycast::gpu
