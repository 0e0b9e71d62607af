// Sub-pixel seeds (slab.frag; SEED_SUBPIXELS, 2 or 4; docs/halo-pipeline.md, "Sub-pixel seeds"):
// the pixel's seeds are the mean of those of SEED_SUBPIXELS rays through points of its footprint
// (SEED_SUBPIXEL_* in PipelineConstants.h), a coverage of the seed as a reduced field's mean seeds
// are, instead of the one point sample of its centre. Each seed ray takes the pixel's slices from
// its first in the chunk to where the colour's ray stopped, with its crossings (the previous
// slice's point sampled again: PREV_POINT is off); the colour is the centre ray's alone.
#if defined(HALOS) && SEED_SUBPIXELS > 1
#define CENTRE_SEEDS false
// Seed ray i's offset from the pixel's centre, in pixels.
vec2 subpixelOffset(int i) {
#if SEED_SUBPIXELS == 2
    return i == 0 ? vec2(SEED_SUBPIXEL_2) : vec2(-SEED_SUBPIXEL_2);
#else
    vec2 o = vec2(SEED_SUBPIXEL_4_NEAR, SEED_SUBPIXEL_4_FAR);
    for (int j = 0; j < i; ++j) o = vec2(o.y, -o.x);
    return o;
#endif
}
// The mean over the seed rays of their seeds from slice ka to kStop, into S (0 on entry).
void subpixelSeeds(Ray centre, int ka, int kStop, inout vec4 S[HALO_GROUPS]) {
    for (int i = 0; i < SEED_SUBPIXELS; ++i) {
        Ray r = pixelRayAt(gl_FragCoord.xy + subpixelOffset(i), centre.kFirst, centre.kLast);
        cutRay(r.ot, r.dt, r.o, r.d);
        vec4 Si[HALO_GROUPS];
        for (int g = 0; g < HALO_GROUPS; ++g) Si[g] = vec4(0.0);
        Crossings x = crossingsBegin(r, ka);
        for (int k = ka; k <= kStop; ++k) {
            float t = sliceT(r, k);
            vec3 p = r.ot + t * r.dt;
            float f = sampleValue(p);
            mat3x4 lGrad[HALO_GROUPS];
            float tfa = seedOpacityAt(p, f, lGrad);
            seedSample(x, r, k, t, f, tfa, uAxes * gradientAt(p), lGrad, Si);
        }
        for (int g = 0; g < HALO_GROUPS; ++g) S[g] += Si[g] * (1.0 / float(SEED_SUBPIXELS));
    }
}
#else
#define CENTRE_SEEDS true
void subpixelSeeds(Ray centre, int ka, int kStop, inout vec4 S[HALO_GROUPS]) {}
#endif
