// The one error path of the library: every user-facing failure is an `Error`, optionally
// carrying the source location; `main` prints it as `file:line:column: error: message` and exits
// 1. Library code never calls exit().
#pragma once

#include <stdexcept>
#include <string>

namespace raycast {

struct SourceLocation {
    std::string file;  // path as the user named it
    int line = 0;      // 1-based; 0 when unknown
    int column = 0;    // 1-based; 0 when unknown
};

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message);
    Error(SourceLocation where, const std::string& message);

    const std::string& message() const { return message_; }
    const SourceLocation& where() const { return where_; }

private:
    SourceLocation where_;
    std::string message_;
};

}  // namespace raycast
