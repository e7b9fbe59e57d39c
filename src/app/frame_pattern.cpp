#include "app/frame_pattern.h"

#include <fmt/core.h>

#include "core/error.h"

namespace raycast {

std::optional<FramePattern> FramePattern::parse(const std::string& output) {
    if (output.find('%') == std::string::npos) return std::nullopt;
    FramePattern pattern;
    bool found = false;
    std::string* text = &pattern.before_;
    for (std::size_t i = 0; i < output.size(); ++i) {
        if (output[i] != '%') {
            *text += output[i];
            continue;
        }
        if (i + 1 < output.size() && output[i + 1] == '%') {
            *text += '%';
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        const bool zeros = j < output.size() && output[j] == '0';
        std::string digits;
        while (j < output.size() && output[j] >= '0' && output[j] <= '9') digits += output[j++];
        if (j >= output.size() || output[j] != 'd' || digits.size() > 2)
            throw Error(fmt::format("output pattern '{}': a '%' must start one integer conversion such as %d or "
                                    "%04d (write %% for a %)",
                                    output));
        if (found)
            throw Error(fmt::format("output pattern '{}' has more than one integer conversion: one takes the frame "
                                    "number",
                                    output));
        found = true;
        pattern.zeros_ = zeros;
        pattern.width_ = digits.empty() ? 0 : std::stoi(digits);
        text = &pattern.after_;
        i = j;
    }
    if (!found) return std::nullopt;  // only %% in the name
    return pattern;
}

std::string FramePattern::path(int frame) const {
    const std::string number = zeros_ ? fmt::format("{:0{}d}", frame, width_) : fmt::format("{:{}d}", frame, width_);
    return before_ + number + after_;
}

}  // namespace raycast
