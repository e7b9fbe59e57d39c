// Test kernel (tests/gpu_kernels_test.cpp): src/gpu/shaders/sampler.glsl for `count` cases, case i
// at pixel = firstPixel + i / n and k = i % n. With SAMPLE_POSITIONS, xy: samplePosition of
// sample k of the pixel's n; otherwise xy: the disc light point k of n of light pixel % 3 and
// image sample pixel % 5, zw: the lens point of that sample when the pixel has n samples.
layout(local_size_x = 64) in;
layout(std430, binding = 0) writeonly buffer Cases { vec4 cases[]; };
uniform uint firstPixel;
uniform int  n;
uniform uint count;
void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= count) return;
    const uint pixel = firstPixel + i / uint(n), k = i % uint(n);
    const uvec2 key = pixelPatternKey(pixel);
#ifdef SAMPLE_POSITIONS
    cases[i] = vec4(samplePosition(key, int(k), n), 0.0, 0.0);
#else
    const uint s = pixel % 5u, light = pixel % 3u;
    const uvec2 shadow = derivedPatternKey(derivedPatternKey(key, SHADOW_PATTERN, light), SHADOW_PATTERN, s);
    cases[i] = vec4(concentricDisc(stratifiedPoint(shadow, int(k), n)),
                    concentricDisc(stratifiedPoint(derivedPatternKey(key, LENS_PATTERN, 0u), int(s), n)));
#endif
}
