// Reading a scene text's object blocks on several threads (issue 20: a million spheres, one
// `Sphere { ... }` a line, as particle exporters write them). The text is cut into chunks at
// line starts; each chunk's reader parses from its start as if it were a block's start, reads
// the object blocks whose readers touch nothing but their block (shape_block.h,
// readsOnlyItsBlock) into the chunk's own arrays, and leaves every other top-level block (Image,
// Material, Mesh, an unknown type, ...) to the scene builder, noting where it stands. A reader
// stops where the next top-level block starts exactly at a later chunk's start (it has "landed"
// there), at the end of the text, or at the first error.
//
// Which starts are true block starts is not known in advance (a chunk may begin inside a
// multi-line block): the builder (scene/build.cpp) reads the text in order, and takes a chunk's
// work only when its own reading arrives exactly at that chunk's start between two top-level
// blocks. From there the chunk's reader parsed exactly what the builder would have, so the
// builder appends the chunk's objects and reads the blocks left to it in order; where the
// chunk's reader stopped on an error, or where appending would pass a limit, the builder reads on
// itself from that block, so the scene, and the first error in file order with its message and
// position, are those of one thread's reading. A speculative reader that started inside a block
// does only wasted work: nothing it read is used.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "core/transform.h"
#include "scene/lexer.h"
#include "scene/scene.h"

namespace raycast {

inline constexpr std::size_t shapeKindCount = 0
#define RAYCAST_KIND_COUNT(Kind, Type, array, gpu) +1
    RAYCAST_SHAPES(RAYCAST_KIND_COUNT)
#undef RAYCAST_KIND_COUNT
    ;

// An object as a chunk read it: its shape's index in the chunk's array of its kind.
struct ChunkObject {
    ShapeRef      shape;
    std::uint32_t transform = Object::untransformed;  // into SceneChunk::transforms
    int           materialId = 0;
    TextPos       materialAt;  // of the Material.Id value; line 0: the block has none
};

// How much of a chunk's arrays the objects up to some block fill.
struct ChunkCounts {
    std::size_t                               objects = 0;
    std::size_t                               transforms = 0;
    std::array<std::uint32_t, shapeKindCount> shapes{};  // per ShapeKind
};

// Where the builder takes over: a place between two top-level blocks.
struct ChunkPlace {
    std::size_t offset = 0;  // of the block's type word (the text's size at its end)
    int         line = 1;
};

// Object blocks read one after another, then either a block left to the builder (`toBuilder`)
// or the place where the chunk's reading stopped.
struct ChunkRun {
    ChunkPlace  begin;      // the run's first block
    ChunkCounts end;        // the chunk's arrays up to the run's end
    ChunkPlace  stop;       // the block after the run
    bool        toBuilder;  // that block is the builder's to read (then another run follows)
};

struct SceneChunk {
    ChunkPlace               start;
    ShapeArrays              shapes;
    std::vector<Transform>   transforms;
    std::vector<ChunkObject> objects;
    std::vector<ChunkRun>    runs;  // never empty once read; the last has toBuilder false
};

class SceneChunks {
public:
    // Cuts `text` into chunks of at least `minChunkBytes` and starts threads - 1 helpers, which
    // read the chunks after the first in order. The text must outlive this.
    SceneChunks(std::string_view text, const std::string& fileName, int threads, std::size_t minChunkBytes);
    ~SceneChunks();  // stops and joins the helpers
    SceneChunks(const SceneChunks&) = delete;
    SceneChunks& operator=(const SceneChunks&) = delete;

    std::size_t size() const { return count_; }
    std::size_t startOf(std::size_t i) const { return slots_[i].chunk.start.offset; }

    // The builder's reading has arrived at chunk i's start: true when no helper has it (the
    // builder reads on itself), false when one has (then await it).
    bool takeOver(std::size_t i);
    // Chunk i once its helper is done with it; the builder reads later chunks meanwhile.
    const SceneChunk& await(std::size_t i);
    // Frees chunk i's arrays once the builder has taken its objects (the scene's peak memory
    // then holds about one chunk's besides the scene's own).
    // Its start stays: other readers read it meanwhile.
    void release(std::size_t i) {
        SceneChunk& chunk = slots_[i].chunk;
        chunk.shapes = {};
        chunk.transforms = {};
        chunk.objects = {};
        chunk.runs = {};
    }

private:
    enum State : int { Free, Builder, Helper, Done };
    struct Slot {
        SceneChunk        chunk;
        std::atomic<int>  state{Free};
        std::atomic<bool> stop{false};  // a reader has passed its start: its work would not be used
    };
    bool claim(std::size_t i);  // Free -> Helper
    bool helpOnce();            // reads the next Free chunk, if any
    void read(std::size_t i);

    std::string_view         text_;
    const std::string&       file_;
    std::size_t              count_ = 0;
    std::unique_ptr<Slot[]>  slots_;
    std::atomic<std::size_t> next_{1};  // the next chunk to try (the first is the builder's)
    std::vector<std::jthread> helpers_;
};

}  // namespace raycast
