// After a generation: the running max A of every channel's halo field (the occlusion image for
// occlusive halos), and for emissive halos the composite of the opacity increase from
// profile(A_old) to profile(A_new) onto the colour (docs/halo-pipeline.md, "Update").
// Defines: EMI_MASK, FIELD_SCALED.
#include "common.glsl"
layout(binding = UNIT_FIELD) uniform sampler2D uField;
layout(binding = UNIT_ACCUMULATED) uniform sampler2D uAccIn;
layout(binding = UNIT_COLOR) uniform sampler2D uColorIn;
layout(binding = UNIT_SEED) uniform sampler2D uSeed;  // cumulative seeds: halos lie outside their objects
uniform vec4 uActive;
uniform float uFieldScale;  // FIELD_SCALED: frame pixels per field pixel
layout(binding = UNIT_SEED_REDUCED) uniform sampler2D uSeedReduced;  // FIELD_SCALED: S at the field's resolution
layout(location = 0) out vec4 oAcc;
layout(location = 1) out vec4 oColor;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 A = texelFetch(uAccIn, px, 0);
#ifdef FIELD_SCALED
    // A reduced field, bilinear at this pixel's centre (uFieldScale frame pixels a field pixel).
    vec4 field = texture(uField, (gl_FragCoord.xy / uFieldScale) / vec2(textureSize(uField, 0)));
#else
    vec4 field = texelFetch(uField, px, 0);
#endif
#ifdef FIELD_SCALED
    // Masked by the field pixels' mean seeds, read bilinearly like the field: the same mask as
    // at the reference size, and no blocks where a large export magnifies the field.
    vec4 mask = texture(uSeedReduced, (gl_FragCoord.xy / uFieldScale) / vec2(textureSize(uSeedReduced, 0)));
#else
    vec4 mask = texelFetch(uSeed, px, 0);
#endif
    vec4 An = max(A, field * (vec4(1.0) - mask) * uActive);
    vec4 I = texelFetch(uColorIn, px, 0);
#if EMI_MASK != 0
    for (int j = 0; j < MAX_HALOS; ++j) {
        if (((EMI_MASK >> j) & 1) == 0) continue;
        float pOld = mapProfile(j, A[j]).a;
        vec4 m = mapProfile(j, An[j]);
        if (m.a > pOld) {
            float inc = 1.0 - (1.0 - m.a) / (1.0 - pOld);
            float t = (1.0 - I.a) * inc;
            I += vec4(m.rgb * t, t);
        }
    }
#endif
    oAcc = An;
    oColor = I;
}
