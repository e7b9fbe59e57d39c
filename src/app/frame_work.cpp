#include "app/frame_work.h"

#include <cstring>

#include "render/cpu_renderer.h"
#include "render/frame_scene.h"
#include "render/render_aov_layers.h"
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

FrameWork::FrameWork(FrameScene& scene, const View& view, const RenderOptions& options, const Output& output,
                     Progress& progress)
    : scene_(scene), view_(view), options_(options), output_(output), progress_(progress) {}

// A frame travels as its RenderStats, then its codes or floats row by row (the layers one after
// another).
void FrameWork::produce(int frame, std::vector<std::byte>& result) const {
    const RenderBackend& backend = scene_.backendFor(frame);
    View view = view_;
    view.camera = cameraAtFrame(scene_.accel().scene(), frame);
    RenderStats stats;
    const std::size_t at = result.size();
    append(result, &stats, 1);  // its figures once it is rendered
    switch (output_.kind) {
        case Kind::Codes: {
            const Image8 image = backend.renderEncoded(view, output_.encoding, options_, &stats);
            append(result, image.rgb.data(), image.rgb.size());
            break;
        }
        case Kind::Floats: {
            const Image image = render(backend, view, options_, &stats);
            append(result, image.rgb.data(), image.rgb.size());
            break;
        }
        case Kind::Layers: {
            const AovLayers layers = renderAovLayers(backend, view, options_, &stats);
            append(result, layers.colour.rgb.data(), layers.colour.rgb.size());
            append(result, layers.normal.rgb.data(), layers.normal.rgb.size());
            append(result, layers.depth.data(), layers.depth.size());
            append(result, layers.id.data(), layers.id.size());
            break;
        }
    }
    std::memcpy(result.data() + at, &stats, sizeof stats);
}

void FrameWork::consume(int frame, std::span<const std::byte> result) {
    RenderStats stats;
    std::memcpy(&stats, result.data(), sizeof stats);
    const std::byte* bytes = result.data() + sizeof stats;
    const auto take = [&](auto* data, std::size_t count) {
        std::memcpy(data, bytes, count * sizeof *data);
        bytes += count * sizeof *data;
    };
    const std::string path = output_.path(frame);
    const int w = view_.width, h = view_.height;
    const std::size_t pixels = static_cast<std::size_t>(w) * h;
    switch (output_.kind) {
        case Kind::Codes: {
            Image8 image(w, h, output_.encoding);
            take(image.rgb.data(), image.rgb.size());
            writeImage(image, path, output_.write);
            break;
        }
        case Kind::Floats: {
            Image image(w, h);
            take(image.rgb.data(), image.rgb.size());
            writeImage(image, path, output_.encoding, output_.write);
            break;
        }
        case Kind::Layers: {
            AovLayers layers{Image(w, h), Image(w, h), std::vector<float>(pixels), std::vector<std::uint32_t>(pixels)};
            take(layers.colour.rgb.data(), layers.colour.rgb.size());
            take(layers.normal.rgb.data(), layers.normal.rgb.size());
            take(layers.depth.data(), pixels);
            take(layers.id.data(), pixels);
            writeImage(layers, path);
            break;
        }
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
