// Shared helpers; the constants in capitals come from render/include/halo/PipelineConstants.h.
// The CPU reference (render/src/CpuReference.cpp) computes the same in double precision.

// x^e for x >= 0 without pow(0, 0) (undefined in GLSL) or overflow: 0^0 = 1, 0^e = 0.
float guardedPow(float x, float e) {
    return exp2(clamp(e * log2(max(x, POW_MIN_BASE)), POW_MIN_EXPONENT, POW_MAX_EXPONENT));
}
vec4 guardedPow(vec4 x, vec4 e) {
    return exp2(clamp(e * log2(max(x, vec4(POW_MIN_BASE))), vec4(POW_MIN_EXPONENT), vec4(POW_MAX_EXPONENT)));
}

// Halo profile j at intensity t: colour and opacity (times the opacity scale), transparent at 0
// with a linear fade over [0, 1/PROFILE_FADE].
uniform vec4 uOpacityScale;
layout(binding = UNIT_PROFILE) uniform sampler2D uProfile;  // PROFILE_SIZE x MAX_HALOS, row j = halo j
vec4 mapProfile(int j, float t) {
    if (!(t > 0.0)) return vec4(0.0);
    t = min(t, 1.0);
    vec4 c = texture(uProfile, vec2((t * float(PROFILE_SIZE - 1) + 0.5) / float(PROFILE_SIZE),
                                    (float(j) + 0.5) / float(MAX_HALOS)));
    c.a = clamp(c.a * uOpacityScale[j] * min(1.0, t * PROFILE_FADE), 0.0, 1.0);
    return c;
}
