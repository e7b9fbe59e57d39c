// The film's sums to 8-bit codes: the mean over the samples, then the sRGB curve or plain
// quantisation, the same codes as the CPU's encode8Bit (src/image/srgb.cpp) for every float.
// The sRGB code of x is the number of code thresholds at or below it: srgbThreshold[k] is the
// smallest float whose code is at least k, which the CPU's exact table gives.

layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba32f, binding = 0) uniform readonly image2D film;
layout(rgba8, binding = 1) uniform writeonly image2D codes;

uniform ivec2 viewSize;
uniform float scale;          // 1 / samples, rounded as the CPU rounds it (0 while the film is empty)
uniform bool  srgb;           // false: linear quantisation
uniform float srgbThreshold[256];  // [0] unused

uint srgbCode(float x) {
    uint lo = 0u, hi = 255u;  // the code is the largest k with srgbThreshold[k] <= x (0 if none)
    while (lo < hi) {
        const uint mid = (lo + hi + 1u) / 2u;
        if (srgbThreshold[mid] <= x) lo = mid;
        else hi = mid - 1u;
    }
    return lo;
}

// round(255 x) with halves up, in double where 255 x + 0.5 is exact for every float.
uint linearCode(float x) { return uint(double(clamp(x, 0.0, 1.0)) * 255.0LF + 0.5LF); }

void main() {
    const ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, viewSize))) return;
    const vec3 mean = imageLoad(film, pixel).rgb * scale;
    uvec3 code;
    for (int c = 0; c < 3; ++c) {
        const float x = isnan(mean[c]) ? 0.0 : mean[c];
        code[c] = srgb ? srgbCode(x) : linearCode(x);
    }
    imageStore(codes, pixel, vec4(vec3(code) / 255.0, 1.0));
}
