#include "viewer/gpu_view.h"

#include <fmt/format.h>

#include "gpu/gpu_renderer.h"
#include "viewer/gl_display.h"

namespace raycast {
namespace {

class GpuViewOnGl final : public GpuView {
public:
    GpuViewOnGl() : context_(gpu::GlContext::adoptCurrent("the viewer's window")) {}

    void setScene(const SceneAccel& accel) override {
        renderer_.reset();
        renderer_ = std::make_unique<gpu::GpuRenderer>(accel, *context_);
    }

    RenderStats renderPass(const View& view, int firstSample, int endSample, const RenderOptions& options) override {
        if (!renderer_) return {};
        gpu::GpuPassStats stats;
        renderer_->accumulate(view, firstSample, endSample, options, &stats);
        renderer_->resolve(Encoding::Srgb);
        return {stats.seconds, stats.rays};
    }

    Image picture() const override {
        if (!renderer_) return {};
        Film film;
        renderer_->readFilm(film);
        return std::move(film).release();
    }

    std::string device() const override {
        return fmt::format("{}, {}; {}", context_->info().renderer, context_->info().version, context_->info().platform);
    }

    void present(int width, int height, const std::vector<OverlayRect>& overlay, Image* capture) override {
        display_.present(renderer_ ? renderer_->displayTexture() : 0, width, height, overlay, capture);
    }

private:
    std::unique_ptr<gpu::GlContext> context_;
    GlDisplay display_;
    std::unique_ptr<gpu::GpuRenderer> renderer_;
};

}  // namespace

std::unique_ptr<GpuView> GpuView::create() { return std::make_unique<GpuViewOnGl>(); }

bool GpuView::hardwareAvailable() {
    try {
        return !gpu::GlContext::createHeadless()->info().software;
    } catch (const gpu::GpuError&) {
        return false;
    }
}

}  // namespace raycast
