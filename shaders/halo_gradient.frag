// H0 = |grad S| per channel (Section 3.2), scaled so a hard 0 -> 1 seed edge gives 1; edge
// pixels replicate (docs/halo-pipeline.md, "Generation"; CPU: generateHaloFieldCpu). Every
// group of four channels (HALO_GROUPS layers) in one pass.
// A reduced field (uScaleQ64 > 64: one field pixel spans uScaleQ64/64 frame pixels) first takes
// the mean of the seeds whose pixel centres fall in the field pixel (HaloFieldLayout), with the
// define FIELD_SCALED (without it, llvmpipe would still run the loops for nothing).
#include "halo_images.glsl"
layout(binding = UNIT_SEED) uniform HALO_IMAGE uSeed;
uniform int uScaleQ64;
uniform ivec2 uFieldMax;  // the last field pixel
layout(location = 0) out vec4 oField[HALO_GROUPS];
#ifdef FIELD_SCALED
layout(location = HALO_GROUPS) out vec4 oSeed[HALO_GROUPS];  // S at the field's resolution, the update's mask
#endif

int fieldPixelOf(int x) { return ((2 * x + 1) * 32) / uScaleQ64; }

vec4 seedAt(ivec2 q, int g) {
    q = clamp(q, ivec2(0), uFieldMax);
#ifndef FIELD_SCALED
    return haloFetch(uSeed, q, g);  // uScaleQ64 == 64
#else
    ivec2 last = haloSize(uSeed) - 1;
    ivec2 a = max(ivec2(0), (q * uScaleQ64) / 64 - 1);
    ivec2 b = min(last, ((q + 1) * uScaleQ64) / 64 + 1);
    vec4 m = vec4(0.0);
    float n = 0.0;
    for (int y = a.y; y <= b.y; ++y) {
        if (fieldPixelOf(y) != q.y) continue;
        for (int x = a.x; x <= b.x; ++x)
            if (fieldPixelOf(x) == q.x) { m += haloFetch(uSeed, ivec2(x, y), g); n += 1.0; }
    }
    return m / max(n, 1.0);
#endif
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    for (int g = 0; g < HALO_GROUPS; ++g) {
        vec4 gx = seedAt(px + ivec2(1, 0), g) - seedAt(px - ivec2(1, 0), g);
        vec4 gy = seedAt(px + ivec2(0, 1), g) - seedAt(px - ivec2(0, 1), g);
        oField[g] = clamp(sqrt(gx * gx + gy * gy), 0.0, 1.0);
#ifdef FIELD_SCALED
        oSeed[g] = seedAt(px, g);
#endif
    }
}
