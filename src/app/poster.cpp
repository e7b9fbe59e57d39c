#include "app/poster.h"

#include <algorithm>

#include "image/write_image.h"
#include "render/bands.h"
#include "scene/limits.h"

namespace raycast {
namespace {

// Large enough that a band's tiles keep every thread busy and the deflate bands of the file are
// compressed whole; small enough that a 32768-wide poster's band is 672 rows (64 MiB of codes).
constexpr std::uint64_t posterBandBytes = 64ull << 20;

}  // namespace

int posterBandRows(const ImageSettings& image, std::uint64_t spare) {
    // The largest band whose bandedPictureBytes fit in `spare`, and at most posterBandBytes.
    const std::uint64_t rowBytes = static_cast<std::uint64_t>(image.width) * 3, fixed = bandedPictureBytes(rowBytes, 0);
    const std::uint64_t bandBytes = spare > fixed ? (spare - fixed) / 2 : 0;
    const int rows = bandRowsFor(image.width, std::min(posterBandBytes, bandBytes));
    return rows < image.height ? rows : 0;
}

RenderStats renderPoster(const CpuRenderer& renderer, const View& view, Encoding encoding, const RenderOptions& options,
                         int bandRows, const std::string& path) {
    ImageStream stream(path, view.width, view.height, encoding);
    RenderStats stats;
    renderInBands(renderer, view, encoding, options, bandRows, [&](const Image8& band) { stream.write(band); }, &stats);
    // A signal after the last tile still keeps the destination as it was: the stream, destroyed
    // unfinished, removes its temporary file.
    if (options.cancel && options.cancel->load()) throw Interrupted();
    stream.finish();
    return stats;
}

}  // namespace raycast
