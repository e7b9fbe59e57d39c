#include "render/backend.h"

#include "image/srgb.h"

namespace raycast {

Image8 RenderBackend::renderEncoded(const View& view, Encoding encoding, const RenderOptions& options,
                                    RenderStats* stats) const {
    const Image image = render(*this, view, options, stats);
    Image8 codes(image.width, image.height, encoding);
    encode8Bit(image.rgb.data(), codes.rgb.data(), codes.rgb.size(), encoding);
    return codes;
}

Image render(const RenderBackend& backend, const View& view, const RenderOptions& options, RenderStats* stats) {
    Film film(view.width, view.height);
    backend.renderPass(view, 0, view.samplesPerPixel, film, options, stats);
    return std::move(film).release();
}

}  // namespace raycast
