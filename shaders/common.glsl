#include "halo_images.glsl"
// Shared helpers; the constants in capitals come from render/core/include/halo/PipelineConstants.h
// and render/gl/include/halo/GlBindings.h. The CPU reference (render/core/src/CpuReference.cpp)
// computes the same in double precision.

// x^e for x >= 0 without pow(0, 0) (undefined in GLSL) or overflow: 0^0 = 1, 0^e = 0.
float guardedPow(float x, float e) {
    return exp2(clamp(e * log2(max(x, POW_MIN_BASE)), POW_MIN_EXPONENT, POW_MAX_EXPONENT));
}
vec4 guardedPow(vec4 x, vec4 e) {
    return exp2(clamp(e * log2(max(x, vec4(POW_MIN_BASE))), vec4(POW_MIN_EXPONENT), vec4(POW_MAX_EXPONENT)));
}

// Halo profile j at intensity t: colour and opacity (times the opacity scale), transparent at 0
// with a linear fade over [0, 1/PROFILE_FADE]. Channel j is component j % 4 of group j / 4.
uniform vec4 uOpacityScale[MAX_HALO_GROUPS];
// PROFILE_SIZE x 2 MAX_HALOS: row j the profile of halo j, row MAX_HALOS + j its premultiplied
// integral from 0 (the profile filter).
layout(binding = UNIT_PROFILE) uniform sampler2D uProfile;
vec4 profileRow(int row, float t) {
    return texture(uProfile, vec2((t * float(PROFILE_SIZE - 1) + 0.5) / float(PROFILE_SIZE),
                                  (float(row) + 0.5) / float(2 * MAX_HALOS)));
}
vec4 mapProfile(int j, float t) {
    if (!(t > 0.0)) return vec4(0.0);
    t = min(t, 1.0);
    vec4 c = profileRow(j, t);
    c.a = clamp(c.a * uOpacityScale[j >> 2][j & 3] * min(1.0, t * PROFILE_FADE), 0.0, 1.0);
    return c;
}
// The integral from 0 to t of halo j's premultiplied profile: the table, linear between its
// entries; 0 below 0, growing with the profile's value at 1 above 1.
vec4 profileIntegral(int j, float t) {
    vec4 c = profileRow(MAX_HALOS + j, clamp(t, 0.0, 1.0));
    if (t > 1.0) {
        vec4 p1 = texelFetch(uProfile, ivec2(PROFILE_SIZE - 1, j), 0);  // profileRow(j, 1.0), unfiltered
        c += (t - 1.0) * vec4(p1.rgb * p1.a, p1.a);
    }
    return c;
}
// The profile box-filtered over [t - w/2, t + w/2], w at least one table entry (the profile
// filter: w is the intensity the field spans within the pixel). The fade and the opacity scale
// apply at t, as in mapProfile.
vec4 mapProfileFiltered(int j, float t, float w) {
    if (!(t > 0.0)) return vec4(0.0);
    w = max(w, PROFILE_FILTER_MIN);
    vec4 pm = (profileIntegral(j, t + 0.5 * w) - profileIntegral(j, max(t - 0.5 * w, 0.0))) / w;
    vec4 c = vec4(pm.a > 0.0 ? pm.rgb / pm.a : vec3(0.0), pm.a);
    c.a = clamp(c.a * uOpacityScale[j >> 2][j & 3] * min(1.0, t * PROFILE_FADE), 0.0, 1.0);
    return c;
}
// The intensity layer g of a field image spans within pixel px (central differences, clamped at
// the edges), channel by channel.
vec4 fieldFootprint(HALO_IMAGE img, ivec2 px, int g) {
    ivec2 hi = haloSize(img) - 1;
    vec4 dx = haloFetch(img, min(px + ivec2(1, 0), hi), g) - haloFetch(img, max(px - ivec2(1, 0), ivec2(0)), g);
    vec4 dy = haloFetch(img, min(px + ivec2(0, 1), hi), g) - haloFetch(img, max(px - ivec2(0, 1), ivec2(0)), g);
    return 0.5 * sqrt(dx * dx + dy * dy);
}
// The bits of `mask` (bit j: channel j) that belong to group g, as bits 0..3.
#define GROUP_BITS(mask, g) (((mask) >> (4 * (g))) & 15)
// The same bits as a bvec4, for mix(x, y, GROUP_ON(mask, g)): a constant where g is one (an
// unrolled loop over the groups), so the compiler drops the work of the channels that are off. A
// uniform in its place left llvmpipe computing every channel.
#define GROUP_ON(mask, g) bvec4((GROUP_BITS(mask, g) & 1) != 0, (GROUP_BITS(mask, g) & 2) != 0, \
                                (GROUP_BITS(mask, g) & 4) != 0, (GROUP_BITS(mask, g) & 8) != 0)
