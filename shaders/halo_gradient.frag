// H0 = |grad S| per channel (Section 3.2), scaled so a hard 0 -> 1 seed edge gives 1; edge
// pixels replicate (docs/halo-pipeline.md, "Generation"; CPU: generateHaloFieldCpu). Every
// group of four channels (HALO_GROUPS layers) in one pass.
// A reduced field (uScaleQ64 > 64: one field pixel spans uScaleQ64/64 frame pixels) first takes
// the box filter of the seeds over the field pixel (each frame pixel by its overlap;
// fieldOverlapQ64 in FrameSetup.h, CpuFrame::reduceSeeds), with the
// define FIELD_SCALED (without it, llvmpipe would still run the loops for nothing).
// The second output is the update's mask (uSeedReduced in halo_update.frag): for a reduced field
// S at the field's resolution, else the seeds filtered by (1 4 1)/6 in x and y, edge pixels
// repeated (kSeedMaskTap* in PipelineConstants.h; CPU: CpuFrame::seedMask). Made here, from the
// 3x3 seeds whose four edge neighbours the gradient reads anyway, instead of by every update
// pixel: the mask at a pixel changes only where S changed within one pixel, which is where a
// limited gradient pass draws (its tiles), and the update, which draws the tiles within the
// field's whole reach, reads it with one fetch instead of nine (docs/halo-pipeline.md, "Seed
// mask filter"). S does not change between a generation's gradient pass and its update.
#include "halo_images.glsl"
layout(binding = UNIT_SEED) uniform HALO_IMAGE uSeed;
uniform int uScaleQ64;
uniform ivec2 uFieldMax;  // the last field pixel
layout(location = 0) out vec4 oField[HALO_GROUPS];
layout(location = HALO_GROUPS) out vec4 oSeed[HALO_GROUPS];  // the update's mask

#ifdef FIELD_SCALED
// Frame pixel x's overlap with field pixel f in 1/64 frame pixels (fieldOverlapQ64, FrameSetup.h).
int overlapQ64(int x, int f) { return max(0, min(64 * x + 64, (f + 1) * uScaleQ64) - max(64 * x, f * uScaleQ64)); }
#endif

vec4 seedAt(ivec2 q, int g) {
    q = clamp(q, ivec2(0), uFieldMax);
#ifndef FIELD_SCALED
    return haloFetch(uSeed, q, g);  // uScaleQ64 == 64
#else
    // The box filter: every frame pixel overlapping field pixel q, weighted by the overlap
    // (whole numbers up to 64^2, exact in float), over the weight inside the frame.
    ivec2 last = haloSize(uSeed) - 1;
    ivec2 a = (q * uScaleQ64) / 64;                  // firstFramePixelOf
    ivec2 b = min(last, ((q + 1) * uScaleQ64 - 1) / 64);  // lastFramePixelOf
    vec4 m = vec4(0.0);
    float n = 0.0;
    for (int y = a.y; y <= b.y; ++y) {
        float wy = float(overlapQ64(y, q.y));
        for (int x = a.x; x <= b.x; ++x) {
            float w = wy * float(overlapQ64(x, q.x));
            m += w * haloFetch(uSeed, ivec2(x, y), g);
            n += w;
        }
    }
    return m / max(n, 1.0);
#endif
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    for (int g = 0; g < HALO_GROUPS; ++g) {
#ifdef FIELD_SCALED
        vec4 gx = seedAt(px + ivec2(1, 0), g) - seedAt(px - ivec2(1, 0), g);
        vec4 gy = seedAt(px + ivec2(0, 1), g) - seedAt(px - ivec2(0, 1), g);
        oField[g] = clamp(sqrt(gx * gx + gy * gy), 0.0, 1.0);
        oSeed[g] = seedAt(px, g);
#else
        // The 3x3 seeds around px, clamped to the image (seedAt): s[1 + dy][1 + dx].
        vec4 s[3][3];
        for (int y = -1; y <= 1; ++y)
            for (int x = -1; x <= 1; ++x) s[y + 1][x + 1] = seedAt(px + ivec2(x, y), g);
        vec4 gx = s[1][2] - s[1][0];
        vec4 gy = s[2][1] - s[0][1];
        oField[g] = clamp(sqrt(gx * gx + gy * gy), 0.0, 1.0);
        // The sums in the order the update made them before (row by row, from 0).
        vec4 m = vec4(0.0);
        for (int y = 0; y < 3; ++y) {
            vec4 row = vec4(0.0);
            for (int x = 0; x < 3; ++x) row += (x == 1 ? SEED_MASK_TAP_CENTRE : SEED_MASK_TAP_OUTER) * s[y][x];
            m += (y == 1 ? SEED_MASK_TAP_CENTRE : SEED_MASK_TAP_OUTER) * row;
        }
        oSeed[g] = m;
#endif
    }
}
