#include "scene/block_reader.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include <fmt/format.h>

#include "core/suggest.h"

namespace raycast {
namespace {

// How a value is named after "found" in messages.
std::string describe(const ast::Value& value, std::span<const double> numbers) {
    switch (value.kind) {
        case ast::Value::Kind::String: return fmt::format("\"{}\"", value.text);
        case ast::Value::Kind::Word:
            return fmt::format("'{}'{}", value.text, nonFiniteHint(value.text));
        case ast::Value::Kind::Numbers: break;
    }
    if (numbers.size() == 1) return fmt::format("{}", numbers[0]);
    return fmt::format("{} numbers", numbers.size());
}

// Blocks up to this many keys are checked for repeats pair by pair, larger ones by sorting.
constexpr std::size_t pairwiseKeys = 32;

}  // namespace

BlockReader::BlockReader(const ast::Block& block, const std::string& fileName)
    : block_(block), file_(fileName), read_(&resource_), known_(&resource_), childTypes_(&resource_) {
    read_.assign(block.entries.size(), false);
    rejectRepeatedKeys();
}

// The error is at the first entry, in file order, whose key an earlier entry already has.
void BlockReader::rejectRepeatedKeys() const {
    const std::vector<ast::Entry>& entries = block_.entries;
    std::size_t repeat = entries.size(), first = 0;
    if (entries.size() <= pairwiseKeys) {
        for (std::size_t i = 1; i < entries.size() && repeat == entries.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                if (entries[j].key == entries[i].key) {
                    repeat = i;
                    first = j;
                    break;
                }
    } else {
        std::vector<std::size_t> order(entries.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return entries[a].key != entries[b].key ? entries[a].key < entries[b].key : a < b;
        });
        for (std::size_t i = 1; i < order.size(); ++i) {
            const bool startsGroup = entries[order[i - 1]].key != entries[order[i]].key;
            const bool secondOfGroup = !startsGroup && (i < 2 || entries[order[i - 2]].key != entries[order[i]].key);
            if (secondOfGroup && order[i] < repeat) {
                repeat = order[i];
                first = order[i - 1];
            }
        }
    }
    if (repeat == entries.size()) return;
    const TextPos firstAt = entries[first].pos;
    throw Error(at(entries[repeat].pos), fmt::format("key '{}' given twice in {} (first at {}:{})", entries[repeat].key,
                                                     block_.type, firstAt.line, firstAt.column));
}

// Keys are unique (checked on construction) and a block has a handful, so a scan finds them.
const ast::Entry* BlockReader::entry(std::string_view key) const {
    for (const ast::Entry& e : block_.entries)
        if (e.key == key) return &e;
    return nullptr;
}

const ast::Entry* BlockReader::find(std::string_view key) {
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
    const ast::Entry* e = entry(key);
    if (e) read_[static_cast<std::size_t>(e - block_.entries.data())] = true;
    return e;
}

// A value of another kind is named ("found 'big'"); a vector of another length is counted
// ("expects 3 numbers, found 2").
void BlockReader::expectCount(const ast::Entry& entry, std::size_t count, std::string_view expected) const {
    const ast::Value& value = entry.value;
    if (value.kind != ast::Value::Kind::Numbers)
        fail(entry.key, fmt::format("'{}' expects {}, found {}", entry.key, expected, describe(value, {})));
    if (value.count != count)
        fail(entry.key, fmt::format("'{}' expects {} number{}, found {}", entry.key, count, count == 1 ? "" : "s",
                                    value.count));
}

std::optional<double> BlockReader::number(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    expectCount(*e, 1, "a number");
    return numbersOf(*e)[0];
}

std::optional<int> BlockReader::integer(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    expectCount(*e, 1, "an integer");
    double x = numbersOf(*e)[0];
    if (std::floor(x) != x) fail(key, fmt::format("'{}' expects an integer, found {}", key, x));
    if (x < INT_MIN || x > INT_MAX)
        fail(key, fmt::format("'{}' expects an integer from {} to {}, found {}", key, INT_MIN, INT_MAX, x));
    return static_cast<int>(x);
}

std::optional<Vec3> BlockReader::vec3(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    expectCount(*e, 3, "3 numbers");
    const std::span<const double> n = numbersOf(*e);
    return Vec3{n[0], n[1], n[2]};
}

std::optional<Colour> BlockReader::colour(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    const ast::Value& value = e->value;
    const std::span<const double> n = numbersOf(*e);
    bool isNumbers = value.kind == ast::Value::Kind::Numbers;
    if (isNumbers && n.size() == 1) return Colour{n[0], n[0], n[0]};
    if (!isNumbers || n.size() != 3)
        fail(key, fmt::format("'{}' expects 3 numbers (r, g, b) or 1 (grey), found {}", key,
                              isNumbers ? fmt::format("{}", n.size()) : describe(value, n)));
    return Colour{n[0], n[1], n[2]};
}

std::optional<std::vector<double>> BlockReader::numbers(std::string_view key, std::size_t count) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    expectCount(*e, count, fmt::format("{} numbers", count));
    const std::span<const double> n = numbersOf(*e);
    return std::vector<double>(n.begin(), n.end());
}

std::optional<bool> BlockReader::boolean(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    const ast::Value& value = e->value;
    if (value.kind == ast::Value::Kind::Word && (value.text == "true" || value.text == "false"))
        return value.text == "true";
    fail(key, fmt::format("'{}' expects true or false, found {}", key, describe(value, numbersOf(*e))));
}

std::optional<Vec3> BlockReader::scalarOrVec3(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    const ast::Value& value = e->value;
    const std::span<const double> n = numbersOf(*e);
    const bool isNumbers = value.kind == ast::Value::Kind::Numbers;
    if (isNumbers && n.size() == 1) return Vec3{n[0], n[0], n[0]};
    if (!isNumbers || n.size() != 3)
        fail(key, fmt::format("'{}' expects 1 number or 3, found {}", key,
                              isNumbers ? fmt::format("{}", n.size()) : describe(value, n)));
    return Vec3{n[0], n[1], n[2]};
}

std::optional<std::string> BlockReader::string(std::string_view key) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    if (e->value.kind != ast::Value::Kind::String)
        fail(key, fmt::format("'{}' expects a quoted string, found {}", key, describe(e->value, numbersOf(*e))));
    return std::string(e->value.text);
}

std::optional<std::string> BlockReader::word(std::string_view key, std::span<const std::string_view> words) {
    const ast::Entry* e = find(key);
    if (!e) return std::nullopt;
    const ast::Value& value = e->value;
    const bool known = value.kind == ast::Value::Kind::Word &&
                       std::find(words.begin(), words.end(), value.text) != words.end();
    if (!known) {
        std::string hint = value.kind == ast::Value::Kind::Word ? didYouMean(value.text, words) : "";
        fail(key, fmt::format("'{}' expects {}, found {}{}", key, fmt::join(words, " or "), describe(value, numbersOf(*e)), hint));
    }
    return std::string(value.text);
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

SourceLocation BlockReader::locationOf(std::string_view key) const { return at(positionOf(key)); }

TextPos BlockReader::positionOf(std::string_view key) const {
    const ast::Entry* e = entry(key);
    return e ? e->value.pos : block_.pos;
}

SourceLocation BlockReader::location() const { return at(block_.pos); }

}  // namespace raycast
