#include "app/frame_work.h"

#include <cstring>

#include "accel/scene_accel.h"
#include "render/cpu_renderer.h"
#include "scene/animation.h"

namespace raycast {
namespace {

template <class T>
void append(std::vector<std::byte>& bytes, const T* data, std::size_t count) {
    const std::size_t at = bytes.size();
    bytes.resize(at + count * sizeof(T));
    std::memcpy(bytes.data() + at, data, count * sizeof(T));
}

}  // namespace

FrameWork::FrameWork(const SceneAccel& accel, TileScheduler& tiles, const View& view, const RenderOptions& options,
                     const Output& output, Progress& progress)
    : accel_(accel), tiles_(tiles), view_(view), options_(options), output_(output), progress_(progress) {}

// A frame travels as its RenderStats, then its floats or codes, row by row.
void FrameWork::produce(int frame, std::vector<std::byte>& result) const {
    View view = view_;
    view.camera = cameraAtFrame(accel_.scene(), frame);
    const CpuRenderer backend(accel_, tiles_);
    RenderStats stats;
    if (output_.floats) {
        const Image image = render(backend, view, options_, &stats);
        append(result, &stats, 1);
        append(result, image.rgb.data(), image.rgb.size());
    } else {
        const Image8 image = backend.renderEncoded(view, output_.encoding, options_, &stats);
        append(result, &stats, 1);
        append(result, image.rgb.data(), image.rgb.size());
    }
}

void FrameWork::consume(int frame, std::span<const std::byte> result) {
    RenderStats stats;
    std::memcpy(&stats, result.data(), sizeof stats);
    const std::span<const std::byte> pixels = result.subspan(sizeof stats);
    const std::string path = output_.path(frame);
    if (output_.floats) {
        Image image(view_.width, view_.height);
        std::memcpy(image.rgb.data(), pixels.data(), image.rgb.size() * sizeof(float));
        writeImage(image, path, output_.encoding, output_.write);
    } else {
        Image8 image(view_.width, view_.height, output_.encoding);
        std::memcpy(image.rgb.data(), pixels.data(), image.rgb.size());
        writeImage(image, path, output_.write);
    }
    {
        std::lock_guard lock(mutex_);
        totals_.seconds += stats.seconds;
        totals_.rays += stats.rays;
        totals_.background += stats.background;
    }
    written_.fetch_add(1);
    progress_.advance(1);
}

RenderStats FrameWork::totals() const {
    std::lock_guard lock(mutex_);
    return totals_;
}

}  // namespace raycast
