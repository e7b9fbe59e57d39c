#include "app/frame_work.h"

#include <cstring>

#include "render/cpu_renderer.h"
#include "render/frame_scene.h"
#include "render/render_aov_layers.h"
#include "scene/animation.h"

namespace raycast {
namespace {

// fn(data, count) for each array of a picture, in the order a frame travels as bytes: the codes
// or floats row by row, or the layers one after another.
template <class PictureImage, class Fn>
void forEachArray(PictureImage& image, Fn&& fn) {
    std::visit(
        [&](auto& picture) {
            if constexpr (requires { picture.colour; }) {
                fn(picture.colour.rgb.data(), picture.colour.rgb.size());
                fn(picture.normal.rgb.data(), picture.normal.rgb.size());
                fn(picture.depth.data(), picture.depth.size());
                fn(picture.id.data(), picture.id.size());
            } else {
                fn(picture.rgb.data(), picture.rgb.size());
            }
        },
        image);
}

}  // namespace

FrameWork::FrameWork(FrameScene& scene, const View& view, const RenderOptions& options, const Output& output,
                     Progress& progress)
    : scene_(scene), view_(view), options_(options), output_(output), progress_(progress) {}

FrameWork::Picture FrameWork::render(int frame) const {
    const RenderBackend& backend = scene_.backendFor(frame);
    View view = view_;
    view.camera = cameraAtFrame(scene_.accel().scene(), frame);
    Picture picture;
    switch (output_.kind) {
        case Kind::Codes: picture.image = backend.renderEncoded(view, output_.encoding, options_, &picture.stats); break;
        case Kind::Floats: picture.image = raycast::render(backend, view, options_, &picture.stats); break;
        case Kind::Layers: picture.image = renderAovLayers(backend, view, options_, &picture.stats); break;
    }
    return picture;
}

void FrameWork::write(int frame, const Picture& picture) {
    const std::string path = output_.path(frame);
    switch (output_.kind) {
        case Kind::Codes: writeImage(std::get<Image8>(picture.image), path, output_.write); break;
        case Kind::Floats: writeImage(std::get<Image>(picture.image), path, output_.encoding, output_.write); break;
        case Kind::Layers: writeImage(std::get<AovLayers>(picture.image), path); break;
    }
    {
        std::lock_guard lock(mutex_);
        totals_.seconds += picture.stats.seconds;
        totals_.rays += picture.stats.rays;
        totals_.background += picture.stats.background;
    }
    written_.fetch_add(1);
    progress_.advance(1);
}

// A frame travels as its RenderStats, then its picture's arrays (forEachArray).
void FrameWork::produce(int frame, std::vector<std::byte>& result) const {
    const Picture picture = render(frame);
    const auto append = [&](const void* data, std::size_t bytes) {
        const std::size_t at = result.size();
        result.resize(at + bytes);
        std::memcpy(result.data() + at, data, bytes);
    };
    append(&picture.stats, sizeof picture.stats);
    forEachArray(picture.image, [&](const auto* data, std::size_t count) { append(data, count * sizeof *data); });
}

void FrameWork::consume(int frame, std::span<const std::byte> result) {
    const int w = view_.width, h = view_.height;
    const std::size_t pixels = static_cast<std::size_t>(w) * h;
    Picture picture;
    switch (output_.kind) {
        case Kind::Codes: picture.image = Image8(w, h, output_.encoding); break;
        case Kind::Floats: picture.image = Image(w, h); break;
        case Kind::Layers:
            picture.image =
                AovLayers{Image(w, h), Image(w, h), std::vector<float>(pixels), std::vector<std::uint32_t>(pixels)};
            break;
    }
    const std::byte* bytes = result.data();
    const auto take = [&](void* data, std::size_t count) {
        std::memcpy(data, bytes, count);
        bytes += count;
    };
    take(&picture.stats, sizeof picture.stats);
    forEachArray(picture.image, [&](auto* data, std::size_t count) { take(data, count * sizeof *data); });
    write(frame, picture);
}

RenderStats FrameWork::totals() const {
    std::lock_guard lock(mutex_);
    return totals_;
}

}  // namespace raycast
