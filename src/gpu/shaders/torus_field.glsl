// The torus's quartic along a ray, for the refinement of root_isolation.glsl (torus.glsl says
// how its roots are bracketed): F(u) = u^4 + c2 u^2 + c1 u + c0 and its derivatives.

vec3 torusQuartic;   // c2, c1, c0 of the ray being cast
bool torusSlope;     // refine F' (for its critical points) instead of F

// F and F', or F' and F'', at u.
vec2 torusAt(float u) {
    const float c2 = torusQuartic.x, c1 = torusQuartic.y, c0 = torusQuartic.z;
    const float u2 = u * u;
    if (torusSlope) return vec2((4.0 * u2 + 2.0 * c2) * u + c1, 12.0 * u2 + 2.0 * c2);
    return vec2(((u2 + c2) * u + c1) * u + c0, (4.0 * u2 + 2.0 * c2) * u + c1);
}

#define RI_AT torusAt
#define RI_REFINE torusRefineRoot
