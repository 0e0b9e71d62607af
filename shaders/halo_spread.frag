// One spreading pass (Section 3.2): H_i = d F_i + (1 - d F_i) H0, F_i the 3x3 Gaussian of
// H_{i-1} with taps uStepPx pixels apart (or uStep, fractional: SPREAD_FRACTIONAL); outside the image reads 0. Every group of four channels
// (HALO_GROUPS layers) in one pass.
#include "halo_images.glsl"
layout(binding = UNIT_SPREAD_IN) uniform HALO_IMAGE uPrev;
layout(binding = UNIT_H0) uniform HALO_IMAGE uH0;
#ifdef SPREAD_FRACTIONAL
// A fractional step (below the reference size, HaloFieldLayout::stepScale): each of the nine
// taps read linearly between texels through a sampler whose border is 0 (outside reads 0, as
// the whole steps' skipped taps do); the CPU sums the same reads as integer taps (spreadTaps).
uniform float uStep;
// Level 0 explicitly: no derivatives for a level of detail (the images have one level).
#ifdef HALO_LAYERED
#define SPREAD_READ(uv, g) textureLod(uPrev, vec3(uv, float(g)), 0.0)
#else
#define SPREAD_READ(uv, g) textureLod(uPrev, uv, 0.0)
#endif
#else
uniform int uStepPx;
#endif
uniform vec4 uSpread[HALO_GROUPS];
layout(location = 0) out vec4 oField[HALO_GROUPS];
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    ivec2 size = haloSize(uPrev);
    const float w[3] = float[3](SPREAD_TAP_OUTER, SPREAD_TAP_CENTRE, SPREAD_TAP_OUTER);
    for (int g = 0; g < HALO_GROUPS; ++g) {
        vec4 F = vec4(0.0);
#ifdef SPREAD_FRACTIONAL
        vec2 inv = 1.0 / vec2(size), centre = vec2(px) + 0.5;
        for (int v = -1; v <= 1; ++v)
            for (int u = -1; u <= 1; ++u)
                F += w[u + 1] * w[v + 1] * SPREAD_READ((centre + uStep * vec2(u, v)) * inv, g);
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
