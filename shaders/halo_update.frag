// After a generation: the running max A of every channel's halo field (the occlusion image for
// occlusive halos), and for emissive halos the composite of the opacity increase from
// profile(A_old) to profile(A_new) onto the colour (docs/halo-pipeline.md, "Update"), the
// increases of every group's channels (HALO_GROUPS layers) together, as media mixed over the chunk.
// Defines: HALO_GROUPS, ACTIVE_MASK and EMI_MASK (bit j: channel j active, emissive), FIELD_SCALED, FILTER_MASK (bit j: channel j filtered), PROFILE_FILTER (emissive
// profiles box-filtered over the intensity A spans within the pixel, before and after the update),
// LAG_BLEND (the field whole plus a share of the next generation's increase, FramePlan::lagBlend).
// UPDATE_STEP (0 when not defined: both in one pass): a limited update with PROFILE_FILTER runs
// in two passes over its tiles, 1 writing the new A (into the other image), 2 compositing from
// the old and the new A read at the pixel and its four neighbours, instead of one pass that
// computed the new A at every neighbour again (HaloPasses::apply).
#include "common.glsl"
#ifndef UPDATE_STEP
#define UPDATE_STEP 0
#endif
#if UPDATE_STEP == 2
layout(binding = UNIT_ACCUMULATED_NEW) uniform HALO_IMAGE uAccNew;  // the new A (step 1's)
// The new A at q (whose old A is a): step 1's, read; outside its tiles both images hold the
// same A, which the update leaves as it is there.
#define NEW_AT(q, g, a) haloFetch(uAccNew, q, g)
#else
#define NEW_AT(q, g, a) updatedAt(q, g, a)
#endif
layout(binding = UNIT_FIELD) uniform HALO_IMAGE uField;
#ifdef LAG_BLEND
// The next generation's field: uBlend of its increase over the due field is added (mixFields in
// the CPU reference; FramePlan::lagBlend, 0 for the last field).
layout(binding = UNIT_FIELD_NEXT) uniform HALO_IMAGE uFieldNext;
uniform float uBlend;
#endif
layout(binding = UNIT_ACCUMULATED) uniform HALO_IMAGE uAccIn;
layout(binding = UNIT_COLOR) uniform sampler2D uColorIn;
uniform float uFieldScale;  // FIELD_SCALED: frame pixels per field pixel
// The mask of the field by the cumulative seeds (halos lie outside their objects), made by the
// generation's gradient pass: FIELD_SCALED, S at the field's resolution; else S filtered.
layout(binding = UNIT_SEED_REDUCED) uniform HALO_IMAGE uSeedReduced;
#ifdef DEPTH_FADE
// The depth fade of the generation this field came from (FramePlan::depthFadeStrengths): the
// field's weight per channel, and how far an emissive halo's colour moves to its far colour.
uniform vec4 uFade[HALO_GROUPS];
uniform vec4 uFarMix[HALO_GROUPS];
uniform vec3 uFarColor[MAX_HALOS];
#endif
#if UPDATE_STEP != 2
layout(location = 0) out vec4 oAcc[HALO_GROUPS];
#endif
#if EMI_MASK != 0 && UPDATE_STEP != 1
layout(location = UPDATE_STEP == 2 ? 0 : HALO_GROUPS) out vec4 oColor;  // without emissive halos the colour is not touched
#endif
// The running max of group g after this update at frame pixel q, whose running max so far is A.
vec4 updatedAt(ivec2 q, int g, vec4 A) {
#ifdef FIELD_SCALED
    // A reduced field, bilinear at this pixel's centre (uFieldScale frame pixels a field pixel),
    // masked by the field pixels' mean seeds, read bilinearly like the field: the same mask as
    // at the reference size, and no blocks where a large export magnifies the field.
    vec2 uv = ((vec2(q) + 0.5) / uFieldScale);
    vec4 field = haloSample(uField, uv / vec2(haloSize(uField)), g);
#ifdef LAG_BLEND
    field += uBlend * max(haloSample(uFieldNext, uv / vec2(haloSize(uField)), g) - field, vec4(0.0));
#endif
    vec4 mask = haloSample(uSeedReduced, uv / vec2(haloSize(uSeedReduced)), g);
#else
    vec4 field = haloFetch(uField, q, g);
#ifdef LAG_BLEND
    field += uBlend * max(haloFetch(uFieldNext, q, g) - field, vec4(0.0));
#endif
    // The seeds filtered by (1 4 1)/6 in x and y, made by the generation's gradient pass
    // (halo_gradient.frag): unfiltered, the point-sampled contour bands cut stair-stepped
    // one-pixel lines into the glow.
    vec4 mask = haloFetch(uSeedReduced, q, g);
#endif
#ifdef DEPTH_FADE
    field *= uFade[g];
#endif
    return max(A, mix(vec4(0.0), field * (vec4(1.0) - mask), GROUP_ON(ACTIVE_MASK, g)));
}
#if EMI_MASK != 0
// Whether an emissive channel of group g has a running max that differs between `a` and `b`.
bool emissiveChanged(int g, vec4 a, vec4 b) {
    bvec4 c = notEqual(a, b);
    int m = GROUP_BITS(EMI_MASK, g);
    return (c.x && (m & 1) != 0) || (c.y && (m & 2) != 0) || (c.z && (m & 4) != 0) || (c.w && (m & 8) != 0);
}
#endif
#if EMI_MASK != 0
// Channel j's opacity increase from pOld to the profile value m, as optical depth s and its
// colour-weighted s m.rgb, added to the pixel's sums.
void addIncrease(int j, float pOld, vec4 m, inout float depth, inout vec3 rgbDepth) {
#ifdef DEPTH_FADE
    m.rgb = mix(m.rgb, uFarColor[j], uFarMix[j >> 2][j & 3]);
#endif
    if (m.a > pOld) {
        float s = -log(max((1.0 - m.a) / (1.0 - pOld), EMISSIVE_MIX_MIN_KEEP));
        depth += s;
        rgbDepth += s * m.rgb;
    }
}
// Channel j's increase from A to An (wOld, wNew: the footprints before and after, read where the
// channel's profile is filtered) added to the pixel's sums.
void increase(int j, vec4 A[HALO_GROUPS], vec4 An[HALO_GROUPS], vec4 wOld[HALO_GROUPS], vec4 wNew[HALO_GROUPS],
              inout float depth, inout vec3 rgbDepth) {
    int g = j >> 2, c = j & 3;
    if (((FILTER_MASK >> j) & 1) != 0)
        addIncrease(j, mapProfileFiltered(j, A[g][c], wOld[g][c]).a, mapProfileFiltered(j, An[g][c], wNew[g][c]), depth,
                    rgbDepth);
    else
        addIncrease(j, mapProfile(j, A[g][c]).a, mapProfile(j, An[g][c]), depth, rgbDepth);
}
#endif
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 A[HALO_GROUPS], An[HALO_GROUPS];
    for (int g = 0; g < HALO_GROUPS; ++g) {
        A[g] = haloFetch(uAccIn, px, g);
        An[g] = NEW_AT(px, g, A[g]);
#if UPDATE_STEP != 2
        oAcc[g] = An[g];
#endif
    }
#if EMI_MASK != 0 && UPDATE_STEP != 1
    vec4 I = texelFetch(uColorIn, px, 0);
    oColor = I;
    // Where no emissive channel's A changes (within the profile filter's footprint), the
    // composite adds nothing: the same profile value before and after.
#ifdef PROFILE_FILTER
    ivec2 hi = haloSize(uAccIn) - 1;
    ivec2 qr = min(px + ivec2(1, 0), hi), ql = max(px - ivec2(1, 0), ivec2(0));
    ivec2 qu = min(px + ivec2(0, 1), hi), qd = max(px - ivec2(0, 1), ivec2(0));
    vec4 ar[HALO_GROUPS], al[HALO_GROUPS], au[HALO_GROUPS], ad[HALO_GROUPS];
    vec4 nr[HALO_GROUPS], nl[HALO_GROUPS], nu[HALO_GROUPS], nd[HALO_GROUPS];
#endif
    bool changed = false;
    for (int g = 0; g < HALO_GROUPS; ++g) {
        if (GROUP_BITS(EMI_MASK, g) == 0) continue;
#ifdef PROFILE_FILTER
        // (Every group with an emissive channel: a group without a filtered one only composites
        // where its pixel changed, which this includes.)
        ar[g] = haloFetch(uAccIn, qr, g);
        al[g] = haloFetch(uAccIn, ql, g);
        au[g] = haloFetch(uAccIn, qu, g);
        ad[g] = haloFetch(uAccIn, qd, g);
        nr[g] = NEW_AT(qr, g, ar[g]);
        nl[g] = NEW_AT(ql, g, al[g]);
        nu[g] = NEW_AT(qu, g, au[g]);
        nd[g] = NEW_AT(qd, g, ad[g]);
        changed = changed || emissiveChanged(g, nr[g], ar[g]) || emissiveChanged(g, nl[g], al[g]) ||
                  emissiveChanged(g, nu[g], au[g]) || emissiveChanged(g, nd[g], ad[g]);
#endif
        changed = changed || emissiveChanged(g, An[g], A[g]);
    }
    if (!changed) return;
    vec4 wOld[HALO_GROUPS], wNew[HALO_GROUPS];  // read only for the filtered channels
#ifdef PROFILE_FILTER
    // fieldFootprint's formula, before and after.
    for (int g = 0; g < HALO_GROUPS; ++g) {
        if (GROUP_BITS(EMI_MASK, g) == 0) continue;
        vec4 ox = ar[g] - al[g], oy = au[g] - ad[g];
        wOld[g] = 0.5 * sqrt(ox * ox + oy * oy);
        vec4 dx = nr[g] - nl[g], dy = nu[g] - nd[g];
        wNew[g] = 0.5 * sqrt(dx * dx + dy * dy);
    }
#endif
    float depth = 0.0;
    vec3 rgbDepth = vec3(0.0);
    // Channel by channel, each call with a constant channel: a loop over the channels was not
    // unrolled, and llvmpipe ran the lookups of every channel, masked (FILTER_MASK, bit j:
    // channel j's profile filtered, FramePlan::filterMask).
#define INCREASE(j) if (((EMI_MASK >> (j)) & 1) != 0) increase(j, A, An, wOld, wNew, depth, rgbDepth);
    EACH_CHANNEL(INCREASE)
    if (depth > 0.0) {
        float t = (1.0 - I.a) * (1.0 - exp(-depth));
        I += vec4(rgbDepth / depth * t, t);
    }
    oColor = I;
#endif
}
