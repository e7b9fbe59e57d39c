// The scene file as written, before any meaning is given to it: blocks of `Key = value;`
// entries, possibly with nested blocks. scene/build.h decides which block types, keys and
// nestings exist.
#pragma once

#include <string>
#include <vector>

#include "scene/lexer.h"

namespace raycast::ast {

struct Value {
    enum class Kind { Numbers, String, Word };
    Kind                kind = Kind::Numbers;
    std::vector<double> numbers;  // Kind::Numbers: one number, or a comma-separated vector
    std::string         text;     // Kind::String: the contents; Kind::Word: the word
    TextPos             pos;      // first token of the value
};

struct Entry {
    std::string key;  // may contain dots: `Material.Id`
    TextPos     pos;  // of the key
    Value       value;
};

struct Block {
    std::string        type;  // `Sphere`
    TextPos            pos;   // of the type word
    std::vector<Entry> entries;
    std::vector<Block> children;  // nested blocks, in file order
};

struct Document {
    std::string        file;  // as the user named it, for messages
    std::vector<Block> blocks;
};

}  // namespace raycast::ast
