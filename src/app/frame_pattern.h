// An output name for the frames of an animation: one printf-style integer conversion (%d, %4d,
// %04d) where the frame number goes, as `-o frames/shot-%04d.png`; %% stands for a %.
#pragma once

#include <optional>
#include <string>

namespace raycast {

class FramePattern {
public:
    // nullopt when `output` holds no % (a single picture's name); throws Error for a % that
    // is not one integer conversion, or for more than one conversion.
    static std::optional<FramePattern> parse(const std::string& output);

    std::string path(int frame) const;  // the name of frame `frame`

private:
    std::string before_, after_;  // the text around the conversion, %% already made %
    int  width_ = 0;              // least digits
    bool zeros_ = false;          // padded with zeros rather than spaces
};

}  // namespace raycast
