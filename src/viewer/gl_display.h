// Drawing into the current window's OpenGL back buffer for the GPU viewer (viewer/gpu_view.h): a picture texture
// stretched over the viewport and the overlay's rectangles blended over it (the two programs of
// src/gpu/shaders/display_*.glsl), and reading back what was drawn.
#pragma once

#include <vector>

#include "gpu/gl_objects.h"
#include "image/image.h"
#include "viewer/overlay.h"

namespace raycast {

class GlDisplay {
public:
    GlDisplay();  // in the current context; throws GpuError when its shaders do not compile

    // Draws `texture` (the picture's 8-bit codes) over the whole `width` x `height` framebuffer,
    // then `overlay`; `capture`, when given, receives the framebuffer as linear values that
    // writeImage encodes back to the screen's codes.
    void present(GLuint texture, int width, int height, const std::vector<OverlayRect>& overlay, Image* capture);

private:
    gpu::Program picture_, overlay_;
    gpu::GlObject<gpu::VertexArrayKind> emptyVertices_, rectVertices_;
    gpu::Buffer rects_;
    std::size_t rectCapacity_ = 0;
};

}  // namespace raycast
