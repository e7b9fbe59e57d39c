// Test kernel (tests/gpu_kernels_test.cpp): samplePosition of src/gpu/shaders/sampler.glsl for
// `count` (pixel, sample) pairs, pixel = firstPixel + i / spp, sample = i % spp.
layout(local_size_x = 64) in;
layout(std430, binding = 0) writeonly buffer Positions { vec2 positions[]; };
uniform uint firstPixel;
uniform int  spp;
uniform uint count;
void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= count) return;
    positions[i] = samplePosition(pixelPatternKey(firstPixel + i / uint(spp)), int(i % uint(spp)), spp);
}
