// Typed getters over one AST block, for the parser's validation stage. Every getter records the
// key it was asked for, given or not, so after the builder has asked for all the keys a block
// type knows, finish() can report every other key as unknown, with the nearest known key as a
// suggestion.
// Keys given twice are rejected on construction; wrong types and vector lengths by the getters.
// A reader is made for every block of a scene, so its bookkeeping lives in an arena inside it
// (std::pmr) and a block of the usual handful of keys costs no allocation.
#pragma once

#include <array>
#include <cstddef>
#include <memory_resource>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/core.h>

#include "core/error.h"
#include "core/vec.h"
#include "scene/ast.h"

namespace raycast {

class BlockReader {
public:
    BlockReader(const ast::Block& block, const std::string& fileName);
    BlockReader(const BlockReader&) = delete;  // its vectors live in its own arena
    BlockReader& operator=(const BlockReader&) = delete;

    // Each returns nullopt when the key is absent and throws when it is present with a value
    // of the wrong type or length.
    std::optional<double>              number(std::string_view key);
    std::optional<int>                 integer(std::string_view key);  // a number with no fraction
    std::optional<Vec3>                vec3(std::string_view key);
    std::optional<Colour>              colour(std::string_view key);   // r, g, b, or one number for grey
    std::optional<std::vector<double>> numbers(std::string_view key, std::size_t count);
    std::optional<bool>                boolean(std::string_view key);  // the words true and false
    std::optional<Vec3>                scalarOrVec3(std::string_view key);  // x, y, z, or one number for all three
    std::optional<std::string>         string(std::string_view key);   // a quoted string
    // A bare word from `words`; another word is an error with a did-you-mean.
    std::optional<std::string>         word(std::string_view key, std::span<const std::string_view> words);

    // The nested blocks of type `type`, in file order; finish() then accepts them. Nested
    // blocks of a type never asked for are errors.
    std::vector<const ast::Block*>     children(std::string_view type);

    // Call once every key of the block type has been asked for: throws for the first key in
    // file order that was never asked for, and for any nested block.
    void finish() const;

    template <class T>
    T require(const std::optional<T>& value, std::string_view key) const {
        if (!value) failAtBlock(fmt::format("missing required key '{}' in {}", key, block_.type));
        return *value;
    }

    // Errors at the value of `key` (at the block when the key is absent, e.g. for a default).
    [[noreturn]] void fail(std::string_view key, const std::string& message) const;
    [[noreturn]] void failAtBlock(const std::string& message) const;

    SourceLocation locationOf(std::string_view key) const;  // of the value; the block's when absent
    TextPos        positionOf(std::string_view key) const;  // locationOf's line and column (no copy of the file name)
    SourceLocation location() const;                        // of the block type
    std::string_view type() const { return block_.type; }   // the block type as written

private:
    const ast::Entry* find(std::string_view key);
    const ast::Entry* entry(std::string_view key) const;
    void              expectCount(const ast::Entry& entry, std::size_t count, std::string_view expected) const;
    void              rejectRepeatedKeys() const;
    std::span<const double> numbersOf(const ast::Entry& entry) const { return block_.numbersOf(entry.value); }
    SourceLocation    at(TextPos pos) const { return SourceLocation{file_, pos.line, pos.column}; }

    const ast::Block&                           block_;
    const std::string&                          file_;
    std::array<std::byte, 512>                  arena_;
    std::pmr::monotonic_buffer_resource         resource_{arena_.data(), arena_.size()};
    std::pmr::vector<bool>                      read_;        // per entry
    std::pmr::vector<std::string_view>          known_;       // keys asked for, in order
    std::pmr::vector<std::string_view>          childTypes_;  // nested block types asked for
};

}  // namespace raycast
