// `raycast render`: scene file in, picture out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "image/write_image.h"

namespace CLI {
class App;
}

namespace raycast {

class Job;

struct RenderCommand {
    std::string scene;                  // scene file
    std::string output;                 // picture to write; default: the scene's name with .png
    std::optional<int> width, height;   // override Image.Width / Image.Height
    std::optional<int> samples;         // override Image.Samples
    int threads = 0;                    // 0: every core
    std::string encoding = "srgb";      // srgb | linear
    int quality = WriteOptions{}.jpegQuality;  // JPEG quality, 1 to 100
    std::string aov = "colour";         // colour | normal | depth | id | all
    std::optional<std::uint64_t> maxMemory;  // bytes the scene and the picture may take; default: what is available
    std::string device = "cpu";         // cpu | gpu | auto (app/gpu_render.h)
    std::string frames;                 // "A:B": frames A to B-1 of the animation; empty: all
    bool resume = false;                // skip frames whose pictures exist
    bool stats = false;
    bool quiet = false;
    bool noPackets = false;

    CLI::App* addTo(CLI::App& app);  // registers the subcommand and its options
    int run(Job& job) const;  // every rank of the job runs it; throws Error
};

}  // namespace raycast
