#include "app/poster.h"

#include <algorithm>

#include "render/bands.h"
#include "render/render_aov_layers.h"

namespace raycast {
namespace {

// Large enough that a band's tiles keep every thread busy and the deflate bands of a PNG are
// compressed whole; small enough that a 32768-wide PNG's band is 672 rows (64 MiB of codes).
constexpr std::uint64_t posterBandBytes = 64ull << 20;

}  // namespace

const PixelCost& pixelCostOf(PictureKind kind) {
    switch (kind) {
        case PictureKind::Floats: return floatsPixelCost;
        case PictureKind::Layers: return layersPixelCost;
        case PictureKind::Codes: break;
    }
    return codesPixelCost;
}

int posterBandRows(const ImageSettings& image, const PixelCost& cost, std::uint64_t spare) {
    // The largest band whose bandedPictureBytes fit in `spare`, and at most posterBandBytes as rendered.
    const std::uint64_t width = static_cast<std::uint64_t>(image.width), fixed = bandedPictureBytes(width, 0, cost);
    const std::uint64_t bandBytes = spare > fixed ? (spare - fixed) * cost.band / (cost.band + cost.file) : 0;
    const int rows = bandRowsFor(width * cost.band, std::min(posterBandBytes, bandBytes));
    return rows < image.height ? rows : 0;
}

RenderStats renderPoster(const CpuRenderer& renderer, const View& view, PictureKind kind, Encoding encoding,
                         const RenderOptions& options, int bandRows, const std::string& path) {
    ImageStream stream(path, view.width, view.height, kind, encoding);
    RenderStats stats;
    renderInBands(view.height, bandRows, options, [&](int y0, int y1, const RenderOptions& o, RenderStats* s) {
        switch (kind) {
            case PictureKind::Codes: stream.write(renderer.renderEncodedRows(view, y0, y1, encoding, o, s)); break;
            case PictureKind::Floats: stream.write(renderer.renderRows(view, y0, y1, o, s)); break;
            case PictureKind::Layers: stream.write(renderAovLayerRows(renderer, view, y0, y1, o, s)); break;
        }
    }, &stats);
    // A signal after the last tile still keeps the destination as it was: the stream, destroyed
    // unfinished, removes its temporary file.
    if (options.cancel && options.cancel->load()) throw Interrupted();
    stream.finish();
    return stats;
}

}  // namespace raycast
