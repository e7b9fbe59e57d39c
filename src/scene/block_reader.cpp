#include "scene/block_reader.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include <fmt/format.h>

#include "core/suggest.h"

namespace raycast {
namespace {

// How a value is named after "found" in messages.
std::string describe(const ast::Value& value) {
    switch (value.kind) {
        case ast::Value::Kind::String: return fmt::format("\"{}\"", value.text);
        case ast::Value::Kind::Word:
            return fmt::format("'{}'{}", value.text, nonFiniteHint(value.text));
        case ast::Value::Kind::Numbers: break;
    }
    if (value.numbers.size() == 1) return fmt::format("{}", value.numbers[0]);
    return fmt::format("{} numbers", value.numbers.size());
}

}  // namespace

BlockReader::BlockReader(const ast::Block& block, const std::string& fileName)
    : block_(block), file_(fileName), read_(block.entries.size(), false) {
    for (std::size_t i = 0; i < block.entries.size(); ++i) {
        const ast::Entry& entry = block.entries[i];
        auto [it, inserted] = index_.emplace(entry.key, i);
        if (!inserted) {
            TextPos first = block.entries[it->second].pos;
            throw Error(at(entry.pos), fmt::format("key '{}' given twice in {} (first at {}:{})", entry.key,
                                                   block.type, first.line, first.column));
        }
    }
}

const ast::Entry* BlockReader::entry(std::string_view key) const {
    auto it = index_.find(key);
    return it == index_.end() ? nullptr : &block_.entries[it->second];
}

const ast::Entry* BlockReader::find(std::string_view key) {
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
    auto it = index_.find(key);
    if (it == index_.end()) return nullptr;
    read_[it->second] = true;
    return &block_.entries[it->second];
}

// A value of another kind is named ("found 'big'"); a vector of another length is counted
// ("expects 3 numbers, found 2").
void BlockReader::expectCount(const ast::Entry& entry, std::size_t count, std::string_view expected) const {
    const ast::Value& value = entry.value;
    if (value.kind != ast::Value::Kind::Numbers)
        fail(entry.key, fmt::format("'{}' expects {}, found {}", entry.key, expected, describe(value)));
    if (value.numbers.size() != count)
        fail(entry.key, fmt::format("'{}' expects {} number{}, found {}", entry.key, count, count == 1 ? "" : "s",
                                    value.numbers.size()));
}

std::optional<double> BlockReader::number(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    expectCount(*e, 1, "a number");
    return e->value.numbers[0];
}

std::optional<int> BlockReader::integer(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    expectCount(*e, 1, "an integer");
    double x = e->value.numbers[0];
    if (std::floor(x) != x) fail(key, fmt::format("'{}' expects an integer, found {}", key, x));
    if (x < INT_MIN || x > INT_MAX)
        fail(key, fmt::format("'{}' expects an integer from {} to {}, found {}", key, INT_MIN, INT_MAX, x));
    return static_cast<int>(x);
}

std::optional<Vec3> BlockReader::vec3(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    expectCount(*e, 3, "3 numbers");
    const std::vector<double>& n = e->value.numbers;
    return Vec3{n[0], n[1], n[2]};
}

std::optional<Colour> BlockReader::colour(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    const ast::Value& value = e->value;
    bool isNumbers = value.kind == ast::Value::Kind::Numbers;
    if (isNumbers && value.numbers.size() == 1) return Colour{value.numbers[0], value.numbers[0], value.numbers[0]};
    if (!isNumbers || value.numbers.size() != 3)
        fail(key, fmt::format("'{}' expects 3 numbers (r, g, b) or 1 (grey), found {}", key,
                              isNumbers ? fmt::format("{}", value.numbers.size()) : describe(value)));
    return Colour{value.numbers[0], value.numbers[1], value.numbers[2]};
}

std::optional<std::vector<double>> BlockReader::numbers(std::string_view key, std::size_t count) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    expectCount(*e, count, fmt::format("{} numbers", count));
    return e->value.numbers;
}

std::optional<bool> BlockReader::boolean(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    const ast::Value& value = e->value;
    if (value.kind == ast::Value::Kind::Word && (value.text == "true" || value.text == "false"))
        return value.text == "true";
    fail(key, fmt::format("'{}' expects true or false, found {}", key, describe(value)));
}

std::optional<Vec3> BlockReader::scalarOrVec3(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    const ast::Value& value = e->value;
    const bool isNumbers = value.kind == ast::Value::Kind::Numbers;
    if (isNumbers && value.numbers.size() == 1) return Vec3{value.numbers[0], value.numbers[0], value.numbers[0]};
    if (!isNumbers || value.numbers.size() != 3)
        fail(key, fmt::format("'{}' expects 1 number or 3, found {}", key,
                              isNumbers ? fmt::format("{}", value.numbers.size()) : describe(value)));
    return Vec3{value.numbers[0], value.numbers[1], value.numbers[2]};
}

std::optional<std::string> BlockReader::string(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    if (e->value.kind != ast::Value::Kind::String)
        fail(key, fmt::format("'{}' expects a quoted string, found {}", key, describe(e->value)));
    return e->value.text;
}

std::optional<std::string> BlockReader::word(std::string_view key, std::span<const std::string_view> words) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    const ast::Value& value = e->value;
    const bool known = value.kind == ast::Value::Kind::Word &&
                       std::find(words.begin(), words.end(), value.text) != words.end();
    if (!known) {
        std::string hint = value.kind == ast::Value::Kind::Word ? didYouMean(value.text, words) : "";
        fail(key, fmt::format("'{}' expects {}, found {}{}", key, fmt::join(words, " or "), describe(value), hint));
    }
    return value.text;
}

std::vector<const ast::Block*> BlockReader::children(std::string_view type) {
    childTypes_.push_back(type);
    std::vector<const ast::Block*> found;
    for (const ast::Block& child : block_.children)
        if (child.type == type) found.push_back(&child);
    return found;
}

void BlockReader::finish() const {
    for (std::size_t i = 0; i < block_.entries.size(); ++i) {
        if (read_[i]) continue;
        const ast::Entry& unknown = block_.entries[i];
        std::string hint = didYouMean(unknown.key, known_);
        if (hint.empty()) hint = fmt::format(" (known keys: {})", fmt::join(known_, ", "));
        throw Error(at(unknown.pos), fmt::format("unknown key '{}' in {}{}", unknown.key, block_.type, hint));
    }
    for (const ast::Block& child : block_.children) {
        if (std::find(childTypes_.begin(), childTypes_.end(), child.type) != childTypes_.end()) continue;
        if (childTypes_.empty())
            throw Error(at(child.pos), fmt::format("block '{}' cannot contain blocks", block_.type));
        throw Error(at(child.pos), fmt::format("block '{}' cannot contain '{}' blocks{}", block_.type, child.type,
                                               didYouMean(child.type, childTypes_)));
    }
}

void BlockReader::fail(std::string_view key, const std::string& message) const { throw Error(locationOf(key), message); }

void BlockReader::failAtBlock(const std::string& message) const { throw Error(location(), message); }

SourceLocation BlockReader::locationOf(std::string_view key) const {
    const ast::Entry* e = entry(key);
    return e ? at(e->value.pos) : location();
}

SourceLocation BlockReader::location() const { return at(block_.pos); }

}  // namespace raycast
