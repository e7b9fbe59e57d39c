// Test kernel (tests/gpu_kernels_test.cpp): the disc light's and the lens's points of
// src/gpu/shaders/sampler.glsl for `count` cases: pixel = firstPixel + i / n, point k = i % n of
// n; the image sample is pixel % 5 and the light pixel % 3. xy: disc light point k of n of that
// light and sample; zw: the lens point of that sample when the pixel has n samples.
layout(local_size_x = 64) in;
layout(std430, binding = 0) writeonly buffer Points { vec4 points[]; };
uniform uint firstPixel;
uniform int  n;
uniform uint count;
void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= count) return;
    const uint pixel = firstPixel + i / uint(n), k = i % uint(n), s = pixel % 5u, light = pixel % 3u;
    const uvec2 key = pixelPatternKey(pixel);
    const uvec2 shadow = derivedPatternKey(derivedPatternKey(key, SHADOW_PATTERN, light), SHADOW_PATTERN, s);
    const vec2 disc = concentricDisc(stratifiedPoint(shadow, int(k), n));
    const vec2 lens = concentricDisc(stratifiedPoint(derivedPatternKey(key, LENS_PATTERN, 0u), int(s), n));
    points[i] = vec4(disc, lens);
}
