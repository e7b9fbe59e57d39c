#include "core/error.h"

#include <fmt/core.h>

namespace raycast {
namespace {

std::string formatError(const SourceLocation& at, const std::string& message) {
    if (at.file.empty()) return fmt::format("error: {}", message);
    if (at.line == 0) return fmt::format("{}: error: {}", at.file, message);
    return fmt::format("{}:{}:{}: error: {}", at.file, at.line, at.column, message);
}

}  // namespace

Error::Error(const std::string& message) : Error(SourceLocation{}, message) {}

Error::Error(SourceLocation where, const std::string& message)
    : std::runtime_error(formatError(where, message)), where_(std::move(where)), message_(message) {}

}  // namespace raycast
