// What a loader throws, as the command line prints it ("file:line:column: message"), or
// "no error": the tests compare whole messages, location included.
#pragma once

#include <string>

#include <fmt/core.h>

#include "core/error.h"

namespace raycast {

std::string errorOf(auto&& f) {
    try {
        f();
    } catch (const Error& e) {
        return fmt::format("{}:{}:{}: {}", e.where().file, e.where().line, e.where().column, e.message());
    }
    return "no error";
}

}  // namespace raycast
