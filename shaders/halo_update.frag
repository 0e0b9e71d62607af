// After a generation: the running max A of every channel's halo field (the occlusion image for
// occlusive halos), and for emissive halos the composite of the opacity increase from
// profile(A_old) to profile(A_new) onto the colour (docs/halo-pipeline.md, "Update").
// Defines: EMI_MASK, FIELD_SCALED, PROFILE_FILTER (emissive profiles box-filtered over the
// intensity A spans within the pixel, before and after the update).
#include "common.glsl"
layout(binding = UNIT_FIELD) uniform sampler2D uField;
layout(binding = UNIT_ACCUMULATED) uniform sampler2D uAccIn;
layout(binding = UNIT_COLOR) uniform sampler2D uColorIn;
layout(binding = UNIT_SEED) uniform sampler2D uSeed;  // cumulative seeds: halos lie outside their objects
uniform vec4 uActive;
uniform float uFieldScale;  // FIELD_SCALED: frame pixels per field pixel
layout(binding = UNIT_SEED_REDUCED) uniform sampler2D uSeedReduced;  // FIELD_SCALED: S at the field's resolution
#ifdef DEPTH_FADE
// The depth fade of the generation this field came from (FramePlan::depthFadeStrengths): the
// field's weight per channel, and how far an emissive halo's colour moves to its far colour.
uniform vec4 uFade;
uniform vec4 uFarMix;
uniform vec3 uFarColor[MAX_HALOS];
#endif
layout(location = 0) out vec4 oAcc;
layout(location = 1) out vec4 oColor;
// The running max after this update at frame pixel q, whose running max so far is A.
vec4 updatedAt(ivec2 q, vec4 A) {
#ifdef FIELD_SCALED
    // A reduced field, bilinear at this pixel's centre (uFieldScale frame pixels a field pixel),
    // masked by the field pixels' mean seeds, read bilinearly like the field: the same mask as
    // at the reference size, and no blocks where a large export magnifies the field.
    vec2 uv = ((vec2(q) + 0.5) / uFieldScale);
    vec4 field = texture(uField, uv / vec2(textureSize(uField, 0)));
    vec4 mask = texture(uSeedReduced, uv / vec2(textureSize(uSeedReduced, 0)));
#else
    vec4 field = texelFetch(uField, q, 0);
    vec4 mask = texelFetch(uSeed, q, 0);
#endif
#ifdef DEPTH_FADE
    field *= uFade;
#endif
    return max(A, field * (vec4(1.0) - mask) * uActive);
}
#if EMI_MASK != 0
// Whether an emissive channel's running max differs between `a` and `b`.
bool emissiveChanged(vec4 a, vec4 b) {
    bvec4 c = notEqual(a, b);
    return (c.x && (EMI_MASK & 1) != 0) || (c.y && (EMI_MASK & 2) != 0) || (c.z && (EMI_MASK & 4) != 0) ||
           (c.w && (EMI_MASK & 8) != 0);
}
#endif
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 A = texelFetch(uAccIn, px, 0);
    vec4 An = updatedAt(px, A);
    vec4 I = texelFetch(uColorIn, px, 0);
    oAcc = An;
    oColor = I;
#if EMI_MASK != 0
    // Where no emissive channel's A changes (within the profile filter's footprint), the
    // composite adds nothing: the same profile value before and after.
#ifdef PROFILE_FILTER
    ivec2 hi = textureSize(uAccIn, 0) - 1;
    ivec2 qr = min(px + ivec2(1, 0), hi), ql = max(px - ivec2(1, 0), ivec2(0));
    ivec2 qu = min(px + ivec2(0, 1), hi), qd = max(px - ivec2(0, 1), ivec2(0));
    vec4 ar = texelFetch(uAccIn, qr, 0), al = texelFetch(uAccIn, ql, 0);
    vec4 au = texelFetch(uAccIn, qu, 0), ad = texelFetch(uAccIn, qd, 0);
    vec4 nr = updatedAt(qr, ar), nl = updatedAt(ql, al), nu = updatedAt(qu, au), nd = updatedAt(qd, ad);
    if (!emissiveChanged(An, A) && !emissiveChanged(nr, ar) && !emissiveChanged(nl, al) &&
        !emissiveChanged(nu, au) && !emissiveChanged(nd, ad))
        return;
    // fieldFootprint's formula, before and after.
    vec4 ox = ar - al, oy = au - ad;
    vec4 wOld = 0.5 * sqrt(ox * ox + oy * oy);
    vec4 dx = nr - nl, dy = nu - nd;
    vec4 wNew = 0.5 * sqrt(dx * dx + dy * dy);
#else
    if (!emissiveChanged(An, A)) return;
#endif
    for (int j = 0; j < MAX_HALOS; ++j) {
        if (((EMI_MASK >> j) & 1) == 0) continue;
#ifdef PROFILE_FILTER
        float pOld = mapProfileFiltered(j, A[j], wOld[j]).a;
        vec4 m = mapProfileFiltered(j, An[j], wNew[j]);
#else
        float pOld = mapProfile(j, A[j]).a;
        vec4 m = mapProfile(j, An[j]);
#endif
#ifdef DEPTH_FADE
        m.rgb = mix(m.rgb, uFarColor[j], uFarMix[j]);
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
