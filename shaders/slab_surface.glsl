// Compositing (slab.frag, Section 3.1), front to back, with surface sub-samples where
// SURFACE_SUBSAMPLES is set (RenderSettings::surfaceSubsamples): where slice sample k's segment
// weighs enough in the pixel, the segment from the previous slice's sample to it is composited as
// SURFACE_SUBSAMPLES sub-samples, k's own the last. They are iterations of the slab's loop (Surface.sub:
// which sub-sample, 0 for a slice sample), each a point classified and shaded like a sample, so
// they cost only the pixels that need them: llvmpipe runs a loop until its last pixel is done but
// the body of an if, or of an inner loop, for every pixel of its SIMD block (3.2x the frame
// without halos with an if, 1.8x with an inner loop of no iterations where none is needed;
// bench/README.md).
// The sub-samples' state along the ray (sub: which sub-sample, 0 for a slice sample; pending:
// sample k's colour and opacity over its part of the step; e: a sub-sample's opacity exponent).
struct Surface {
    int sub;
    vec4 pending;
    float e;
};
#ifdef SURFACE_SUBSAMPLES
Surface surfaceBegin(float expo) {
    Surface sf;
    sf.sub = 0;
    sf.pending = vec4(0.0);
    sf.e = expo / float(SURFACE_SUBSAMPLES);
    return sf;
}
// Whether the loop is inside a sample's sub-samples (it stays at sample k). A macro, not a
// function: the loop's exit tests written with a call changed a few CT head pixels by an ulp.
#define SUBSAMPLING(sf) ((sf).sub > 0)
// The ray parameter of the loop's point: slice sample t, or one of the sub-samples before it.
float subsampleT(Surface sf, Ray r, float t) {
    if (sf.sub > 0) t -= (1.0 - float(sf.sub) / float(SURFACE_SUBSAMPLES)) * uStep / r.c;
    return t;
}
// Composites the loop's point (colour rgb, transfer function opacity tfa, a over a slice step)
// onto I where it is a sub-sample, or keeps slice sample k for after its segment's sub-samples;
// false where the slab composites it as a plain sample (in slab.frag, as before the split: the
// images stay the same bit for bit).
bool surfaceSubsample(inout Surface sf, inout vec4 I, vec3 rgb, float tfa, float a, int k, int kFirst) {
    if (sf.sub > 0) {
        float ws = (1.0 - I.a) * (1.0 - pow(1.0 - clamp(tfa, 0.0, 1.0), sf.e));
        I += vec4(rgb * ws, ws);
        if (++sf.sub == SURFACE_SUBSAMPLES) {  // the segment's last: sample k itself
            float wk = (1.0 - I.a) * sf.pending.a;
            I += vec4(sf.pending.rgb * wk, wk);
            sf.sub = 0;
        }
        return true;
    }
    if ((1.0 - I.a) * a >= SURFACE_SUBSAMPLE_WEIGHT && k > kFirst) {
        sf.pending = vec4(rgb, 1.0 - pow(1.0 - clamp(tfa, 0.0, 1.0), sf.e));
        sf.sub = 1;
        return true;
    }
    return false;
}
#else
Surface surfaceBegin(float expo) {
    Surface sf;
    sf.sub = 0;
    sf.pending = vec4(0.0);
    sf.e = 0.0;
    return sf;
}
#define SUBSAMPLING(sf) false
float subsampleT(Surface sf, Ray r, float t) { return t; }
bool surfaceSubsample(inout Surface sf, vec4 I, vec3 rgb, float tfa, float a, int k, int kFirst) { return false; }
#endif
