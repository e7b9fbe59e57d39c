#include "viewer/gl_display.h"

#include <cstdint>

#include "gpu/gl_debug.h"
#include "gpu/shader_sources.h"
#include "viewer/srgb_decode.h"

namespace raycast {
namespace {

gpu::Program displayProgram(const char* file) {
    const std::string text(gpu::shaderSource(file));
    return gpu::Program({{GL_VERTEX_SHADER, {{"defines", "#version 450 core\n#define VERTEX\n"}, {file, text}}},
                    {GL_FRAGMENT_SHADER, {{"defines", "#version 450 core\n"}, {file, text}}}});
}

gpu::GlObject<gpu::VertexArrayKind> vertexArray() {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    return gpu::GlObject<gpu::VertexArrayKind>(id);
}

}  // namespace

GlDisplay::GlDisplay()
    : picture_(displayProgram("display_picture.glsl")), overlay_(displayProgram("display_overlay.glsl")),
      emptyVertices_(vertexArray()), rectVertices_(vertexArray()) {
    // One instance per rectangle: ivec4 at offset 0, four normalised bytes at 16.
    const GLuint vao = rectVertices_.id();
    glEnableVertexArrayAttrib(vao, 0);
    glVertexArrayAttribIFormat(vao, 0, 4, GL_INT, 0);
    glVertexArrayAttribBinding(vao, 0, 0);
    glEnableVertexArrayAttrib(vao, 1);
    glVertexArrayAttribFormat(vao, 1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 16);
    glVertexArrayAttribBinding(vao, 1, 0);
    glVertexArrayBindingDivisor(vao, 0, 1);
    gpu::checkGl("setting up the window's drawing");
}

void GlDisplay::present(GLuint texture, int width, int height, const std::vector<OverlayRect>& overlay, Image* capture) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_FRAMEBUFFER_SRGB);  // the texture holds the screen's codes already
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    if (texture) {
        glUseProgram(picture_.id());
        glBindTextureUnit(0, texture);
        glBindVertexArray(emptyVertices_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    if (!overlay.empty()) {
        if (overlay.size() > rectCapacity_) {
            rectCapacity_ = overlay.size() * 2;
            rects_ = gpu::Buffer(rectCapacity_ * sizeof(OverlayRect), nullptr, GL_DYNAMIC_STORAGE_BIT, "the overlay");
            glVertexArrayVertexBuffer(rectVertices_.id(), 0, rects_.id(), 0, sizeof(OverlayRect));
        }
        glNamedBufferSubData(rects_.id(), 0, static_cast<GLsizeiptr>(overlay.size() * sizeof(OverlayRect)), overlay.data());
        glUseProgram(overlay_.id());
        glProgramUniform2f(overlay_.id(), overlay_.uniform("windowSize"), static_cast<float>(width), static_cast<float>(height));
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glBindVertexArray(rectVertices_.id());
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(overlay.size()));
        glDisable(GL_BLEND);
    }
    if (capture) {
        std::vector<std::uint8_t> codes(static_cast<std::size_t>(width) * height * 3);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadBuffer(GL_BACK);
        glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, codes.data());
        *capture = Image(width, height);
        // GL's rows go up from the bottom; the image's go down from the top.
        for (int y = 0; y < height; ++y) {
            const std::uint8_t* row = &codes[static_cast<std::size_t>(height - 1 - y) * width * 3];
            float* out = capture->pixel(0, y);
            for (int i = 0; i < width * 3; ++i) out[i] = linearFromSrgb8(row[i]);
        }
    }
    glBindVertexArray(0);
    gpu::checkGl("drawing the window");
}

}  // namespace raycast
