// One spreading pass (Section 3.2): H_i = d F_i + (1 - d F_i) H0, F_i the 3x3 Gaussian of
// H_{i-1} with taps uStep pixels apart; outside the image reads 0.
layout(binding = UNIT_SPREAD_IN) uniform sampler2D uPrev;
layout(binding = UNIT_H0) uniform sampler2D uH0;
uniform int uStepPx;
uniform vec4 uSpread;
layout(location = 0) out vec4 oField;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(uPrev, 0);
    const float w[3] = float[3](SPREAD_TAP_OUTER, SPREAD_TAP_CENTRE, SPREAD_TAP_OUTER);
    vec4 F = vec4(0.0);
    for (int v = -1; v <= 1; ++v)
        for (int u = -1; u <= 1; ++u) {
            ivec2 q = px + uStepPx * ivec2(u, v);
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
            F += w[u + 1] * w[v + 1] * texelFetch(uPrev, q, 0);
        }
    vec4 dF = uSpread * F;
    oField = dF + (vec4(1.0) - dF) * texelFetch(uH0, px, 0);
}
