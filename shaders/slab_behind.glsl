// Colour termination (slab.frag; HALOS, SEEDS_ONLY; docs/halo-pipeline.md, "Colour termination"):
// once a pixel is uColorTermination opaque, what its later samples would add lies behind that
// opacity (at most 1 - it of a channel), so they are neither shaded nor composited; but hidden
// structures still seed halos, so with halos the ray goes on, seeding. COLOR_STOPPED(sf, I):
// whether the loop's point is such a sample, tested at a slice sample (a segment's surface
// sub-samples, once begun, finish), as the rays' own termination is. Without halos the ray has
// stopped there (uTermination), and the test is left out.
// SEEDS_ONLY: a tile every pixel of which is colour-terminated (SlabPass draws those apart on
// llvmpipe, whose lanes run both sides of a branch): seedsBehind takes the chunk's slice samples
// for their seeds alone, as the sample loop would: the value, the transfer function's opacity
// with the labels (seedOpacityAt: no colour, no volume colours, no label tint), the gradient, and
// seedSample with the same crossings' state.
#ifdef HALOS
#define COLOR_STOPPED(sf, I) (!SUBSAMPLING(sf) && (I).a >= uColorTermination)
#else
#define COLOR_STOPPED(sf, I) false
#endif

#if defined(HALOS) && defined(SEEDS_ONLY)
// Slice samples k..kb of the chunk (k <= kb), seeds only.
void seedsBehind(inout Crossings x, Ray r, int k, int kb, inout vec4 S[HALO_GROUPS]) {
    do {
        float t = sliceT(r, k);
        vec3 p = r.ot + t * r.dt;
        float f = sampleValue(p);
        mat3x4 lGrad[HALO_GROUPS];
        float tfa = seedOpacityAt(p, f, lGrad);
        seedSample(x, r, k, t, f, tfa, uAxes * gradientAt(p), lGrad, S);
    } while (++k <= kb);
}
#endif
