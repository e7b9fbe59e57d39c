// The viewer's picture: the resolved codes' texture (8-bit sRGB codes, row 0 at the top) stretched
// over the window with linear filtering, as the CPU viewer's SDL renderer stretches a preview.
// The codes go to the window's framebuffer as they are (no GL_FRAMEBUFFER_SRGB): they are already
// the screen's codes. One triangle covers the viewport; VERTEX selects the stage.

#ifdef VERTEX
out vec2 uv;
void main() {
    const vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));  // (0,0) (2,0) (0,2)
    uv = vec2(corner.x, 1.0 - corner.y);  // the window's bottom (y = -1) shows the picture's last row
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
#else
in vec2 uv;
layout(binding = 0) uniform sampler2D picture;
out vec4 colour;
void main() { colour = vec4(texture(picture, uv).rgb, 1.0); }
#endif
