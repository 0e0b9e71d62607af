// Shared helpers. Keep in step with render/src/CpuReference.cpp and FrameSetup.h.

// x^e for x >= 0 without pow(0, 0) (undefined in GLSL) or overflow: 0^0 = 1, 0^e = 0.
float guardedPow(float x, float e) {
    return exp2(clamp(e * log2(max(x, 1e-30)), -126.0, 100.0));
}
vec4 guardedPow(vec4 x, vec4 e) {
    return exp2(clamp(e * log2(max(x, vec4(1e-30))), vec4(-126.0), vec4(100.0)));
}

// Halo profile j at intensity t: colour and opacity (times the opacity scale), transparent at 0
// with a linear fade over [0, 1/256] (kProfileFade).
uniform vec4 uOpacityScale;
layout(binding = 4) uniform sampler2D uProfile;  // 256 x 4, row j = halo j
vec4 mapProfile(int j, float t) {
    if (!(t > 0.0)) return vec4(0.0);
    t = min(t, 1.0);
    vec4 c = texture(uProfile, vec2((t * 255.0 + 0.5) / 256.0, (float(j) + 0.5) / 4.0));
    c.a = clamp(c.a * uOpacityScale[j] * min(1.0, t * 256.0), 0.0, 1.0);
    return c;
}
