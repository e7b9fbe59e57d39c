#include "scene/scene_chunks.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>

#include "core/error.h"
#include "scene/block_reader.h"
#include "scene/memory_budget.h"
#include "scene/parser.h"
#include "scene/shape_block.h"

namespace raycast {
namespace {

bool isNameStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

// A chunk starts at the first line at or after `from` that begins with a name (a block type, if
// the line starts a block): the usual export writes one block a line, unindented. Lines that
// begin otherwise (indented keys, comments, closing braces) are passed over, a few of them.
std::size_t lineStartAfter(std::string_view text, std::size_t from) {
    constexpr int linesTried = 64;
    std::size_t at = from;
    for (int tried = 0; tried < linesTried; ++tried) {
        const std::size_t newline = text.find('\n', at == 0 ? 0 : at - 1);
        if (newline == std::string_view::npos || newline + 1 >= text.size()) return text.size();
        at = newline + 1;
        if (isNameStart(text[at])) return at;
        ++at;
    }
    return text.size();
}

// The object blocks a chunk's reader reads itself: each kind whose reader touches only its
// block (shape_block.h), by block name.
using ChunkReader = void (*)(const ast::Block&, const std::string&, SceneChunk&);

template <class Shape, Shape (*read)(ShapeBlock&)>
void readObject(const ast::Block& block, const std::string& file, SceneChunk& chunk) {
    // The reader does not touch these (readsOnlyItsBlock); ShapeBlock asks for them all the same.
    static Scene                                unusedScene;
    static std::map<std::string, std::uint32_t> unusedFiles;
    static MemoryBudget                         unusedMemory(std::numeric_limits<std::uint64_t>::max());
    static const std::string                    unusedDir;
    BlockReader keys(block, file);
    ShapeBlock  shapeBlock(keys, unusedScene, unusedDir, file, unusedFiles, unusedMemory);
    Shape       shape = read(shapeBlock);
    std::vector<Shape>& shapes = chunk.shapes.of<Shape>();
    ChunkObject object{ShapeRef{ShapeTraits<Shape>::kind, static_cast<std::uint32_t>(shapes.size())},
                       Object::untransformed, 0, TextPos{}};
    if (shapeBlock.materialId) {
        object.materialId = *shapeBlock.materialId;
        object.materialAt = shapeBlock.materialAt;
    }
    if (!isIdentity(shapeBlock.worldFromObject)) {
        object.transform = static_cast<std::uint32_t>(chunk.transforms.size());
        chunk.transforms.emplace_back(shapeBlock.worldFromObject);
    }
    chunk.objects.push_back(object);
    shapes.push_back(std::move(shape));
}

struct ChunkReaderOf {
    std::string_view name;
    ChunkReader      read;
};

std::vector<ChunkReaderOf> chunkReaders() {
    std::vector<ChunkReaderOf> readers;
#define RAYCAST_CHUNK_READER(Kind, Type, array, gpu)                                \
    if constexpr (readsOnlyItsBlock<Type>)                                            \
        for (std::string_view name : blockNames<Type>()) readers.push_back({name, &readObject<Type, &read##Kind##Block>});
    RAYCAST_SHAPES(RAYCAST_CHUNK_READER)
#undef RAYCAST_CHUNK_READER
    return readers;
}

ChunkCounts countsOf(const SceneChunk& chunk) {
    ChunkCounts counts{chunk.objects.size(), chunk.transforms.size(), {}};
    forEachShapeType([&]<class Shape>(std::type_identity<Shape>) {
        counts.shapes[static_cast<std::size_t>(ShapeTraits<Shape>::kind)] =
            static_cast<std::uint32_t>(chunk.shapes.of<Shape>().size());
    });
    return counts;
}

}  // namespace

SceneChunks::SceneChunks(std::string_view text, const std::string& fileName, int threads, std::size_t minChunkBytes)
    : text_(text), file_(fileName) {
    // Several chunks a thread, so that the builder, which appends them in order, seldom waits
    // for the one it needs while the others are read.
    constexpr std::size_t chunksPerThread = 8;
    const std::size_t wanted = std::max<std::size_t>(
        1, std::min(static_cast<std::size_t>(std::max(threads, 1)) * chunksPerThread, text.size() / std::max<std::size_t>(minChunkBytes, 1)));
    std::vector<ChunkPlace> starts{{0, 1}};
    std::size_t             line = 1;
    for (std::size_t k = 1; k < wanted; ++k) {
        const std::size_t at = lineStartAfter(text, std::max(k * (text.size() / wanted), starts.back().offset + 1));
        if (at >= text.size()) break;
        line += static_cast<std::size_t>(std::count(text.begin() + static_cast<std::ptrdiff_t>(starts.back().offset),
                                                    text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
        starts.push_back({at, static_cast<int>(std::min<std::size_t>(line, std::numeric_limits<int>::max()))});
    }
    count_ = starts.size();
    slots_ = std::make_unique<Slot[]>(count_);
    for (std::size_t i = 0; i < count_; ++i) slots_[i].chunk.start = starts[i];
    slots_[0].state = Builder;
    for (int t = 1; t < threads && static_cast<std::size_t>(t) < count_; ++t)
        helpers_.emplace_back([this] {
            while (helpOnce()) {
            }
        });
}

SceneChunks::~SceneChunks() {
    for (std::size_t i = 0; i < count_; ++i) slots_[i].stop = true;
    next_ = count_;
    helpers_.clear();  // joins
}

bool SceneChunks::claim(std::size_t i) {
    int free = Free;
    return slots_[i].state.compare_exchange_strong(free, Helper);
}

bool SceneChunks::helpOnce() {
    for (;;) {
        const std::size_t i = next_.fetch_add(1);
        if (i >= count_) return false;
        if (!claim(i)) continue;
        read(i);
        slots_[i].state = Done;
        slots_[i].state.notify_all();
        return true;
    }
}

bool SceneChunks::takeOver(std::size_t i) {
    int free = Free;
    return slots_[i].state.compare_exchange_strong(free, Builder) || slots_[i].state == Builder;
}

const SceneChunk& SceneChunks::await(std::size_t i) {
    // Read later chunks rather than wait, while there are any left.
    while (slots_[i].state != Done)
        if (!helpOnce()) slots_[i].state.wait(Helper);
    return slots_[i].chunk;
}

// Reads from the chunk's start until the next top-level block starts at a later chunk's start
// (those passed over are told to stop), at the end of the text, or up to the block that holds
// the first error (the builder reads that block again and reports the error).
void SceneChunks::read(std::size_t i) {
    static const std::vector<ChunkReaderOf> readers = chunkReaders();
    SceneChunk& chunk = slots_[i].chunk;
    const std::size_t reserved = static_cast<std::size_t>(
        std::count(text_.begin() + static_cast<std::ptrdiff_t>(chunk.start.offset),
                   text_.begin() + static_cast<std::ptrdiff_t>(i + 1 < count_ ? startOf(i + 1) : text_.size()), '\n'));
    chunk.objects.reserve(reserved + 1);
    ChunkRun    run{chunk.start, {}, chunk.start, false};
    std::size_t later = i + 1;  // the first chunk whose start the reading has not passed
    try {
        Parser parser(text_, file_, chunk.start.offset, chunk.start.line);
        for (;;) {
            const ChunkPlace at{parser.nextOffset(), parser.nextLine()};
            run.stop = at;
            while (later < count_ && startOf(later) < at.offset) slots_[later++].stop = true;
            if (later < count_ && startOf(later) == at.offset) break;  // landed
            if (slots_[i].stop.load(std::memory_order_relaxed)) break;
            const ast::Block* block = parser.next();
            if (!block) break;
            auto reader = std::find_if(readers.begin(), readers.end(),
                                       [&](const ChunkReaderOf& r) { return r.name == block->type; });
            if (reader != readers.end()) {
                reader->read(*block, file_, chunk);
                continue;
            }
            run.end = countsOf(chunk);
            run.toBuilder = true;
            chunk.runs.push_back(run);
            run = ChunkRun{{parser.nextOffset(), parser.nextLine()}, {}, {}, false};
        }
    } catch (const Error&) {
        // An error in the block at run.stop: the builder reads on from there, and reports it.
    } catch (...) {
        // No memory, say, part way through an object: none of the chunk is used.
        chunk.runs.clear();
        run = ChunkRun{chunk.start, {}, chunk.start, false};
        chunk.runs.push_back(run);
        return;
    }
    run.end = countsOf(chunk);
    run.toBuilder = false;
    chunk.runs.push_back(run);
}

}  // namespace raycast
