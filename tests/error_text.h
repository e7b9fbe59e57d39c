// The full text an error reports, `file:line:column: error: message`, as `main` prints it:
// the tests compare it exactly.
#pragma once

#include <string>

#include "core/error.h"

namespace raycast {

template <class Call>
std::string errorText(Call&& call) {
    try {
        call();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace raycast
