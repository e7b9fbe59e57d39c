// The frames of a render command as work to deal: each frame rendered whole (its tiles over the
// given tile scheduler) into bytes on any rank, and written on the rank that assembles, through
// a temporary file, as a single picture is.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <variant>

#include "cluster/item_dealer.h"
#include "image/write_image.h"
#include "render/progress.h"
#include "render/backend.h"
#include "render/tile_scheduler.h"
#include "render/view.h"

namespace raycast {

class FrameScene;

class FrameWork : public DealtWork {
public:
    using Kind = PictureKind;  // what a frame travels and is written as
    struct Output {
        Kind kind;
        Encoding encoding;                          // of the 8-bit codes
        WriteOptions write;
        std::function<std::string(int)> path;       // of frame k
    };
    // Keeps references to all but `view` (the camera of frame 0; each frame gets its own); frames
    // render through the backend `scene` gives for each (the CPU on a tile scheduler, or the
    // GPU: app/gpu_render.h), one frame at a time.
    FrameWork(FrameScene& scene, const View& view, const RenderOptions& options, const Output& output,
              Progress& progress);

    // A frame rendered: its figures and its picture, of the output's kind.
    struct Picture {
        RenderStats stats;
        std::variant<Image8, Image, AovLayers> image;
    };
    Picture render(int frame) const;
    // Writes frame `frame` (on the rank that assembles) and counts it in written() and totals().
    void write(int frame, const Picture& picture);

    // Between ranks a frame travels as bytes: render(), then write() of the bytes' picture. A
    // process that renders and writes its own frames calls render() and write() directly, with
    // no copy of the picture.
    void produce(int frame, std::vector<std::byte>& result) const override;
    void consume(int frame, std::span<const std::byte> result) override;

    int written() const { return written_.load(); }
    RenderStats totals() const;  // of the frames written; seconds: their render times summed

private:
    FrameScene& scene_;
    const View view_;
    const RenderOptions& options_;
    const Output& output_;
    Progress& progress_;
    std::atomic<int> written_{0};
    mutable std::mutex mutex_;
    RenderStats totals_;
};

}  // namespace raycast
