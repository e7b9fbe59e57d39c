// The viewer's overlay text: rectangles in window pixels from the top-left (the text's dark boxes
// and its font's lit pixels, viewer/overlay.h), one instance each, blended over the picture.

#ifdef VERTEX
layout(location = 0) in ivec4 rect;   // x, y, width, height
layout(location = 1) in vec4 rgba;    // 8-bit codes, normalised
uniform vec2 windowSize;
out vec4 fill;
void main() {
    const vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));  // a strip of four
    const vec2 pixel = vec2(rect.xy) + corner * vec2(rect.zw);
    gl_Position = vec4(pixel.x / windowSize.x * 2.0 - 1.0, 1.0 - pixel.y / windowSize.y * 2.0, 0.0, 1.0);
    fill = rgba;
}
#else
in vec4 fill;
out vec4 colour;
void main() { colour = fill; }
#endif
