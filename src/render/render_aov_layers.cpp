#include "render/render_aov_layers.h"

#include <cmath>

#include "render/cpu_renderer.h"

namespace raycast {

namespace {

// The four passes through `render(view, options, stats)`, each a float picture (of the whole view,
// or of a band of its rows), turned into the layers' units.
template <class Render>
AovLayers layersOf(const Render& render, const View& view, const RenderOptions& options, RenderStats* stats) {
    RenderStats total;
    auto pass = [&](Aov aov) {
        RenderOptions o = options;
        o.aov = aov;
        o.progress = options.progress && aov == Aov::Colour;  // the AOV passes take a fraction of its time
        View v = view;
        if (aov != Aov::Colour) v.samplesPerPixel = 1;
        RenderStats s;
        Image image = render(v, o, &s);
        total.seconds += s.seconds;
        total.rays += s.rays;
        total.background += s.background;
        return image;
    };
    AovLayers layers;
    layers.colour = pass(Aov::Colour);
    layers.normal = pass(Aov::Normal);
    const Image depth = pass(Aov::Depth), index = pass(Aov::ObjectIndex);
    const std::size_t pixels = static_cast<std::size_t>(depth.width) * depth.height;
    layers.depth.resize(pixels);
    layers.id.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
        const bool hit = index.rgb[3 * i] > 0;
        layers.id[i] = static_cast<std::uint32_t>(index.rgb[3 * i]);
        layers.depth[i] = hit ? depth.rgb[3 * i] : INFINITY;
        for (int c = 0; c < 3; ++c) {  // the Normal AOV's (N + 1) / 2 back to N
            float& n = layers.normal.rgb[3 * i + c];
            n = hit ? 2 * n - 1 : 0;
        }
    }
    if (stats) *stats = total;
    return layers;
}

}  // namespace

AovLayers renderAovLayers(const RenderBackend& backend, const View& view, const RenderOptions& options,
                          RenderStats* stats) {
    return layersOf([&](const View& v, const RenderOptions& o, RenderStats* s) { return render(backend, v, o, s); },
                    view, options, stats);
}

AovLayers renderAovLayerRows(const CpuRenderer& renderer, const View& view, int rowBegin, int rowEnd,
                             const RenderOptions& options, RenderStats* stats) {
    return layersOf([&](const View& v, const RenderOptions& o,
                        RenderStats* s) { return renderer.renderRows(v, rowBegin, rowEnd, o, s); },
                    view, options, stats);
}

AovLayers renderAovLayers(const SceneAccel& accel, const RenderOptions& options, RenderStats* stats) {
    TbbTileScheduler scheduler;
    return renderAovLayers(CpuRenderer(accel, scheduler), sceneView(accel.scene()), options, stats);
}

}  // namespace raycast
