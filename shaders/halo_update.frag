// After a generation: the running max A of every channel's halo field (the occlusion image for
// occlusive halos), and for emissive halos the composite of the opacity increase from
// profile(A_old) to profile(A_new) onto the colour (docs/halo-pipeline.md, "Update"), channel by
// channel in order over every group of four (HALO_GROUPS layers).
// Defines: HALO_GROUPS, EMI_MASK (bit j: channel j), FIELD_SCALED, PROFILE_FILTER (emissive
// profiles box-filtered over the intensity A spans within the pixel, before and after the update).
#include "common.glsl"
layout(binding = UNIT_FIELD) uniform sampler2DArray uField;
layout(binding = UNIT_ACCUMULATED) uniform sampler2DArray uAccIn;
layout(binding = UNIT_COLOR) uniform sampler2D uColorIn;
layout(binding = UNIT_SEED) uniform sampler2DArray uSeed;  // cumulative seeds: halos lie outside their objects
uniform vec4 uActive[HALO_GROUPS];
uniform float uFieldScale;  // FIELD_SCALED: frame pixels per field pixel
layout(binding = UNIT_SEED_REDUCED) uniform sampler2DArray uSeedReduced;  // FIELD_SCALED: S at the field's resolution
#ifdef DEPTH_FADE
// The depth fade of the generation this field came from (FramePlan::depthFadeStrengths): the
// field's weight per channel, and how far an emissive halo's colour moves to its far colour.
uniform vec4 uFade[HALO_GROUPS];
uniform vec4 uFarMix[HALO_GROUPS];
uniform vec3 uFarColor[MAX_HALOS];
#endif
layout(location = 0) out vec4 oAcc[HALO_GROUPS];
layout(location = HALO_GROUPS) out vec4 oColor;
// The running max of group g after this update at frame pixel q, whose running max so far is A.
vec4 updatedAt(ivec2 q, int g, vec4 A) {
#ifdef FIELD_SCALED
    // A reduced field, bilinear at this pixel's centre (uFieldScale frame pixels a field pixel),
    // masked by the field pixels' mean seeds, read bilinearly like the field: the same mask as
    // at the reference size, and no blocks where a large export magnifies the field.
    vec2 uv = ((vec2(q) + 0.5) / uFieldScale);
    vec4 field = texture(uField, vec3(uv / vec2(textureSize(uField, 0).xy), g));
    vec4 mask = texture(uSeedReduced, vec3(uv / vec2(textureSize(uSeedReduced, 0).xy), g));
#else
    vec4 field = texelFetch(uField, ivec3(q, g), 0);
    vec4 mask = texelFetch(uSeed, ivec3(q, g), 0);
#endif
#ifdef DEPTH_FADE
    field *= uFade[g];
#endif
    return max(A, field * (vec4(1.0) - mask) * uActive[g]);
}
#if EMI_MASK != 0
// Whether an emissive channel of group g has a running max that differs between `a` and `b`.
bool emissiveChanged(int g, vec4 a, vec4 b) {
    bvec4 c = notEqual(a, b);
    int m = GROUP_BITS(EMI_MASK, g);
    return (c.x && (m & 1) != 0) || (c.y && (m & 2) != 0) || (c.z && (m & 4) != 0) || (c.w && (m & 8) != 0);
}
#endif
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 A[HALO_GROUPS], An[HALO_GROUPS];
    for (int g = 0; g < HALO_GROUPS; ++g) {
        A[g] = texelFetch(uAccIn, ivec3(px, g), 0);
        An[g] = updatedAt(px, g, A[g]);
        oAcc[g] = An[g];
    }
    vec4 I = texelFetch(uColorIn, px, 0);
    oColor = I;
#if EMI_MASK != 0
#ifdef PROFILE_FILTER
    ivec2 hi = textureSize(uAccIn, 0).xy - 1;
    ivec2 qr = min(px + ivec2(1, 0), hi), ql = max(px - ivec2(1, 0), ivec2(0));
    ivec2 qu = min(px + ivec2(0, 1), hi), qd = max(px - ivec2(0, 1), ivec2(0));
    vec4 wOld[HALO_GROUPS], wNew[HALO_GROUPS];
#endif
    // Where no emissive channel's A changes (within the profile filter's footprint), the
    // composite adds nothing: the same profile value before and after.
    bool changed = false;
    for (int g = 0; g < HALO_GROUPS; ++g) {
        if (GROUP_BITS(EMI_MASK, g) == 0) continue;
        changed = changed || emissiveChanged(g, An[g], A[g]);
#ifdef PROFILE_FILTER
        vec4 ar = texelFetch(uAccIn, ivec3(qr, g), 0), al = texelFetch(uAccIn, ivec3(ql, g), 0);
        vec4 au = texelFetch(uAccIn, ivec3(qu, g), 0), ad = texelFetch(uAccIn, ivec3(qd, g), 0);
        vec4 nr = updatedAt(qr, g, ar), nl = updatedAt(ql, g, al), nu = updatedAt(qu, g, au), nd = updatedAt(qd, g, ad);
        changed = changed || emissiveChanged(g, nr, ar) || emissiveChanged(g, nl, al) || emissiveChanged(g, nu, au) ||
                  emissiveChanged(g, nd, ad);
        // fieldFootprint's formula, before and after.
        vec4 ox = ar - al, oy = au - ad;
        wOld[g] = 0.5 * sqrt(ox * ox + oy * oy);
        vec4 dx = nr - nl, dy = nu - nd;
        wNew[g] = 0.5 * sqrt(dx * dx + dy * dy);
#endif
    }
    if (!changed) return;
    for (int j = 0; j < 4 * HALO_GROUPS; ++j) {
        if (((EMI_MASK >> j) & 1) == 0) continue;
        int g = j >> 2, c = j & 3;
#ifdef PROFILE_FILTER
        float pOld = mapProfileFiltered(j, A[g][c], wOld[g][c]).a;
        vec4 m = mapProfileFiltered(j, An[g][c], wNew[g][c]);
#else
        float pOld = mapProfile(j, A[g][c]).a;
        vec4 m = mapProfile(j, An[g][c]);
#endif
#ifdef DEPTH_FADE
        m.rgb = mix(m.rgb, uFarColor[j], uFarMix[g][c]);
#endif
        if (m.a > pOld) {
            float inc = 1.0 - (1.0 - m.a) / (1.0 - pOld);
            float t = (1.0 - I.a) * inc;
            I += vec4(m.rgb * t, t);
        }
    }
    oColor = I;
#endif
}
