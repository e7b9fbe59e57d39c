// The CPU's sample pattern (src/render/sampler.cpp), the same positions to float precision: one
// sample is the pixel centre; a square count is a jittered grid; other counts are Latin
// hypercube (n-rooks) samples. Positions depend only on the pixel and the sample index.
//
// The pattern hashes 64-bit counters with SplitMix64; GLSL 4.50 has no 64-bit integers, so they
// are uvec2 (x: low word, y: high word), multiplied with umulExtended.

uvec2 add64(uvec2 a, uvec2 b) {
    uint carry;
    const uint low = uaddCarry(a.x, b.x, carry);
    return uvec2(low, a.y + b.y + carry);
}

uvec2 mul64(uvec2 a, uvec2 b) {  // a * b mod 2^64
    uint high, low;
    umulExtended(a.x, b.x, high, low);
    return uvec2(low, high + a.x * b.y + a.y * b.x);
}

uvec2 xorShift64(uvec2 z, int s) {  // z ^ (z >> s), 0 < s < 32
    return z ^ uvec2((z.x >> s) | (z.y << (32 - s)), z.y >> s);
}

// SplitMix64 finaliser (Steele, Lea and Flood 2014).
uvec2 mix64(uvec2 z) {
    z = add64(z, uvec2(0x7f4a7c15u, 0x9e3779b9u));
    z = mul64(xorShift64(z, 30), uvec2(0x1ce4e5b9u, 0xbf58476du));
    z = mul64(xorShift64(z, 27), uvec2(0x133111ebu, 0x94d049bbu));
    return xorShift64(z, 31);
}

// The CPU's (h >> 11) * 2^-53 to float: its top 24 bits, truncated so that it stays below 1.
float unitFloat(uvec2 h) { return float(h.y >> 8) * (1.0 / 16777216.0); }

uint mod64(uvec2 h, uint n) {  // h mod n for n <= 65536: every product stays below 2^32
    const uint wordMod = (0xffffffffu % n + 1u) % n;  // 2^32 mod n
    return ((h.y % n) * wordMod + h.x % n) % n;
}

uint gcd(uint a, uint b) {
    while (b != 0u) {
        const uint r = a % b;
        a = b;
        b = r;
    }
    return a;
}

const uvec2 SAMPLE_SEED = uvec2(0x61737421u, 0x72617963u);

// The pattern keys of render/sampler.h: the pixel's own, and one derived from a key for another
// use of the same sample (purpose LENS_PATTERN or SHADOW_PATTERN, index the light or the sample).
const uint LENS_PATTERN = 1u;
const uint SHADOW_PATTERN = 2u;
uvec2 pixelPatternKey(uint pixel) { return mix64(uvec2(pixel, 0u) ^ SAMPLE_SEED); }
uvec2 derivedPatternKey(uvec2 key, uint purpose, uint index) {
    return mix64(add64(mix64(key ^ mix64(uvec2(purpose, 0u))), uvec2(index, 0u)));
}

// Point s of n stratified points in [0, 1)^2 of the pattern `base` (the CPU's stratifiedPoint).
vec2 stratifiedPoint(uvec2 base, int s, int n) {
    const uint sample2 = 2u * uint(s);
    const float jx = unitFloat(mix64(add64(base, uvec2(sample2, 0u))));
    const float jy = unitFloat(mix64(add64(base, uvec2(sample2 + 1u, 0u))));
    const int side = int(round(sqrt(float(n))));
    if (side * side == n) return vec2((float(s % side) + jx) / float(side), (float(s / side) + jy) / float(side));
    // Latin hypercube: the y stratum is the affine permutation (a s + b) mod n, a coprime to n.
    const uint count = uint(n);
    uint a = mod64(mix64(base ^ uvec2(0x5bd1e995u, 0u)), count) | 1u;
    while (gcd(a, count) != 1u) a += 2u;
    const uint b = mod64(mix64(base ^ uvec2(0x1b873593u, 0u)), count);
    const uint ys = ((a % count) * uint(s) + b) % count;
    return vec2((float(s) + jx) / float(n), (float(ys) + jy) / float(n));
}

// Where sample `s` of `spp` lies in the pixel whose pattern key is `pixelKey`, in [0, 1)^2 from
// the pixel's top-left corner.
vec2 samplePosition(uvec2 pixelKey, int s, int spp) { return spp <= 1 ? vec2(0.5) : stratifiedPoint(pixelKey, s, spp); }

// The unit square onto the unit disc (Shirley and Chiu 1997), as the CPU's concentricDisc.
vec2 concentricDisc(vec2 square) {
    const float a = 2.0 * square.x - 1.0, b = 2.0 * square.y - 1.0;
    if (a == 0.0 && b == 0.0) return vec2(0.0);
    const float quarter = 0.78539816339744831;
    const bool wide = abs(a) > abs(b);
    const float r = wide ? a : b;
    const float phi = wide ? quarter * (b / a) : 2.0 * quarter - quarter * (a / b);
    return r * vec2(cos(phi), sin(phi));
}
