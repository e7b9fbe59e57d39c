#include "render/render_aov_layers.h"

#include <cmath>

namespace raycast {

AovLayers renderAovLayers(const SceneAccel& accel, const RenderOptions& options, RenderStats* stats) {
    return renderAovLayers([&](const RenderOptions& o, RenderStats* s) { return render(accel, o, s); }, options, stats);
}

AovLayers renderAovLayers(const AovRender& render, const RenderOptions& options, RenderStats* stats) {
    RenderStats total;
    auto pass = [&](Aov aov) {
        RenderOptions o = options;
        o.aov = aov;
        o.progress = options.progress && aov == Aov::Colour;  // the AOV passes take a fraction of its time
        RenderStats s;
        Image image = render(o, &s);
        total.seconds += s.seconds;
        total.rays += s.rays;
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

}  // namespace raycast
