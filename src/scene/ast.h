// The scene file as written, before any meaning is given to it: blocks of `Key = value;`
// entries, possibly with nested blocks. scene/build.h decides which block types, keys and
// nestings exist. Names and strings point into the scene text, and a block keeps the numbers of
// all its entries in one array, so a block costs no allocation once the parser's storage has
// grown to the size of the largest block.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scene/lexer.h"

namespace raycast::ast {

struct Value {
    enum class Kind { Numbers, String, Word };
    Kind             kind = Kind::Numbers;
    std::size_t      first = 0, count = 0;  // Kind::Numbers: its numbers in Block::numbers (one, or a vector)
    std::string_view text;                  // Kind::String: the contents; Kind::Word: the word
    TextPos          pos;                   // first token of the value
};

struct Entry {
    std::string_view key;  // may contain dots: `Material.Id`
    TextPos          pos;  // of the key
    Value            value;
};

struct Block {
    std::string_view    type;  // `Sphere`
    TextPos             pos;   // of the type word
    std::vector<Entry>  entries;
    std::vector<Block>  children;  // nested blocks, in file order
    std::vector<double> numbers;   // the numbers of every entry's value, in order

    std::span<const double> numbersOf(const Value& value) const { return {numbers.data() + value.first, value.count}; }
};

struct Document {
    std::string        file;  // as the user named it, for messages
    std::vector<Block> blocks;
};

}  // namespace raycast::ast
