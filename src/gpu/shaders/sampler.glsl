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

// Where sample `s` of `spp` lies in pixel `pixel` (row * width + column), in [0, 1)^2 from the
// pixel's top-left corner.
vec2 samplePosition(uint pixel, int s, int spp) {
    if (spp <= 1) return vec2(0.5);
    const uvec2 base = mix64(uvec2(pixel, 0u) ^ SAMPLE_SEED);
    const uint sample2 = 2u * uint(s);
    const float jx = unitFloat(mix64(add64(base, uvec2(sample2, 0u))));
    const float jy = unitFloat(mix64(add64(base, uvec2(sample2 + 1u, 0u))));
    const int side = int(round(sqrt(float(spp))));
    if (side * side == spp) return vec2((float(s % side) + jx) / float(side), (float(s / side) + jy) / float(side));
    // Latin hypercube: the y stratum is the affine permutation (a s + b) mod n, a coprime to n.
    const uint n = uint(spp);
    uint a = mod64(mix64(base ^ uvec2(0x5bd1e995u, 0u)), n) | 1u;
    while (gcd(a, n) != 1u) a += 2u;
    const uint b = mod64(mix64(base ^ uvec2(0x1b873593u, 0u)), n);
    const uint ys = ((a % n) * uint(s) + b) % n;
    return vec2((float(s) + jx) / float(spp), (float(ys) + jy) / float(spp));
}
