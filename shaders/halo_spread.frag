// One spreading pass (Section 3.2): H_i = d F_i + (1 - d F_i) H0, F_i the 3x3 Gaussian of
// H_{i-1} with taps uStepPx pixels apart (or SPREAD_TAPS fractional ones); outside the image reads 0. Every group of four channels
// (HALO_GROUPS layers) in one pass.
#include "halo_images.glsl"
layout(binding = UNIT_SPREAD_IN) uniform HALO_IMAGE uPrev;
layout(binding = UNIT_H0) uniform HALO_IMAGE uH0;
#ifdef SPREAD_TAPS
// A fractional step (below the reference size, HaloFieldLayout::stepScale): the taps along
// each axis, offsets and weights (spreadTaps in FrameSetup.h; SPREAD_TAPS 3 or 5 of them), the
// 3x3 Gaussian's reads at -s, 0, s each linear between the pixels around it.
uniform int uTapOffset[SPREAD_TAPS];
uniform float uTapWeight[SPREAD_TAPS];
#else
uniform int uStepPx;
#endif
uniform vec4 uSpread[HALO_GROUPS];
layout(location = 0) out vec4 oField[HALO_GROUPS];
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    ivec2 size = haloSize(uPrev);
#ifndef SPREAD_TAPS
    const float w[3] = float[3](SPREAD_TAP_OUTER, SPREAD_TAP_CENTRE, SPREAD_TAP_OUTER);
#endif
    for (int g = 0; g < HALO_GROUPS; ++g) {
        vec4 F = vec4(0.0);
#ifdef SPREAD_TAPS
        for (int b = 0; b < SPREAD_TAPS; ++b)
            for (int a = 0; a < SPREAD_TAPS; ++a) {
                ivec2 q = px + ivec2(uTapOffset[a], uTapOffset[b]);
                if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
                F += uTapWeight[a] * uTapWeight[b] * haloFetch(uPrev, q, g);
            }
#else
        for (int v = -1; v <= 1; ++v)
            for (int u = -1; u <= 1; ++u) {
                ivec2 q = px + uStepPx * ivec2(u, v);
                if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
                F += w[u + 1] * w[v + 1] * haloFetch(uPrev, q, g);
            }
#endif
        vec4 dF = uSpread[g] * F;
        oField[g] = dF + (vec4(1.0) - dF) * haloFetch(uH0, px, g);
    }
}
