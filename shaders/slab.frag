// The slab pass (Sections 3.1 and 4 of the paper; SlabPass.h): one pass over a chunk of
// view-aligned slices [uKBegin, uKEnd] (M slices, or all of them when no halo is active). At
// each slice along the pixel's ray: sample the volume, classify the sample, shade it and tint it
// by the occlusive halos so far, composite it front to back onto the colour so far, and seed the
// halos; once the colour is uColorTermination opaque, only seed (slab_behind.glsl). The output
// seed is the max over the chunk's slices, max-blended into the cumulative seed image S
// (docs/halo-pipeline.md, "Seed accumulation", says why S is never cleared). The halo images
// hold HALO_GROUPS groups of four channels (halo_images.glsl: channel j is component j % 4 of
// group j / 4).
// Each step's features live in a file of their own that names its defines and supplies stubs
// where they are off; which defines a frame's program takes is decided in one place,
// pipeline/SlabVariant.cpp (slabVariant).
#include "common.glsl"
#include "slab_frame.glsl"        // the textures, the pixel's ray, sampleValue, gradientAt
#include "slab_colors.glsl"       // VOLUME_COLORS: a colour volume's own colours
#include "slab_labels.glsl"       // LABEL_DISPLAY, LABEL_SOLID, LABEL_MASK: the label tables
#include "slab_classify.glsl"     // classifiedAt, seedOpacityAt
#include "slab_tint.glsl"         // OCC_MASK, PROFILE_FILTER: the occlusive halos' tint
#include "slab_shade.glsl"        // SHADING: shadedColor
#include "slab_surface.glsl"      // SURFACE_SUBSAMPLES: composite
#include "slab_cuts.glsl"         // CUT_FADE, CUT_PLANES: cutRay, cutWeight
#include "slab_focus.glsl"        // FOCUS, FOCUS_MASK: positionInfluence
#include "slab_seed.glsl"         // HALOS and the channel masks: h_v, h_d, the edge term, seedAt
#include "slab_label_seeds.glsl"  // LABEL_MASK: seeds at the labels' edges (SEEDS)
#include "slab_substeps.glsl"     // SEED_SUBSTEPS: seed samples between slices
#include "slab_crossings.glsl"    // SEED_CROSSINGS, PREV_POINT: seedSample
#include "slab_behind.glsl"       // HALOS, SEEDS_ONLY: COLOR_STOPPED, seedsBehind
#include "slab_outputs.glsl"      // MERGE_SEEDS, TILE_TERMINATION: writeOutputs

// The pixel's chunk: the colour I composited over it and the max S of its seeds.
void slab(ivec2 px, out vec4 I, out vec4 S[HALO_GROUPS]) {
    I = texelFetch(uColorIn, px, 0);
    for (int g = 0; g < HALO_GROUPS; ++g) S[g] = vec4(0.0);
    Ray r = pixelRay(px);
    int ka = max(r.kFirst, uKBegin), kb = min(r.kLast, uKEnd);
    if (ka > kb || I.a >= uTermination) return;
    cutRay(r.ot, r.dt, r.o, r.d);
    Crossings x = crossingsBegin(r, ka);
#ifdef SEEDS_ONLY
    seedsBehind(x, r, ka, kb, S);  // a tile whose every pixel is colour-terminated
#else
    float expo = (uStep / r.c) / uUnit;  // the opacity correction for the step
    float occKeep;
    vec3 occAdd;
    occlusiveTints(px, occKeep, occAdd);
    Surface sf = surfaceBegin(expo);
    // do-while: llvmpipe runs a for loop's body once more with every pixel masked off before it
    // leaves (its loops test at the end); the pixels without a sample in the chunk returned above.
    int k = ka;
    do {
        float t = subsampleT(sf, r, sliceT(r, k));
        vec3 p = r.ot + t * r.dt;
        float f = sampleValue(p);                                                   // sample
        float solidShow;
        mat3x4 lGrad[HALO_GROUPS];
        vec4 tf = classifiedAt(p, f, solidShow, lGrad);                             // classify
        float a = 1.0 - pow(1.0 - clamp(tf.a, 0.0, 1.0), expo);
        vec3 g = uAxes * gradientAt(p);
        bool isSample = !SUBSAMPLING(sf);
        if (!COLOR_STOPPED(sf, I)) {  // behind uColorTermination only the seeds (slab_behind.glsl)
            vec3 rgb = shadedColor(p, tf, g, solidShow, r.dWorld, occKeep, occAdd); // shade, tint
            if (!surfaceSubsample(sf, I, rgb, tf.a, a, k, r.kFirst)) {               // composite
                float w = (1.0 - I.a) * a;
                I += vec4(rgb * w, w);
            }
        }
        if (isSample) seedSample(x, r, k, t, f, tf.a, g, lGrad, S);                 // seed
        if (!SUBSAMPLING(sf) && I.a >= uTermination) break;
    } while (SUBSAMPLING(sf) || ++k <= kb);
#endif
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 I, S[HALO_GROUPS];
    readPrevPoint(px);
    slab(px, I, S);
    writeOutputs(px, I, S);
}
