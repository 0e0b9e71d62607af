// Compositing (slab.frag, Section 3.1), front to back, with surface sub-samples where
// SURFACE_SUBSAMPLES is set (RenderSettings::surfaceSubsamples): where slice sample k's segment
// weighs enough in the pixel, the segment from the previous slice's sample to it is composited as
// SURFACE_SUBSAMPLES sub-samples, k's own the last. They are iterations of the slab's loop (gSub:
// which sub-sample, 0 for a slice sample), each a point classified and shaded like a sample, so
// they cost only the pixels that need them: llvmpipe runs a loop until its last pixel is done but
// the body of an if, or of an inner loop, for every pixel of its SIMD block (3.2x the frame
// without halos with an if, 1.8x with an inner loop of no iterations where none is needed;
// bench/README.md).
#ifdef SURFACE_SUBSAMPLES
int gSub = 0;
vec4 gPending = vec4(0.0);  // sample k's colour and opacity over its part of the step
float gSubExpo;             // a sub-sample's opacity exponent
void surfaceBegin(float expo) { gSubExpo = expo / float(SURFACE_SUBSAMPLES); }
// Whether the loop is inside a sample's sub-samples (it stays at sample k).
bool subsampling() { return gSub > 0; }
// The ray parameter of the loop's point: slice sample t, or one of the sub-samples before it.
float subsampleT(float t) {
    if (gSub > 0) t -= (1.0 - float(gSub) / float(SURFACE_SUBSAMPLES)) * uStep / gRay.c;
    return t;
}
// Composites the loop's point (colour rgb, transfer function opacity tfa, a over a slice step)
// onto I; true where it is a slice sample (which seeds).
bool composite(inout vec4 I, vec3 rgb, float tfa, float a, int k) {
    bool isSample = gSub == 0;
    if (!isSample) {
        float ws = (1.0 - I.a) * (1.0 - pow(1.0 - clamp(tfa, 0.0, 1.0), gSubExpo));
        I += vec4(rgb * ws, ws);
        if (++gSub == SURFACE_SUBSAMPLES) {  // the segment's last: sample k itself
            float wk = (1.0 - I.a) * gPending.a;
            I += vec4(gPending.rgb * wk, wk);
            gSub = 0;
        }
    } else if ((1.0 - I.a) * a >= SURFACE_SUBSAMPLE_WEIGHT && k > gRay.kFirst) {
        gPending = vec4(rgb, 1.0 - pow(1.0 - clamp(tfa, 0.0, 1.0), gSubExpo));
        gSub = 1;
    } else {
        float w = (1.0 - I.a) * a;
        I += vec4(rgb * w, w);
    }
    return isSample;
}
#else
void surfaceBegin(float expo) {}
bool subsampling() { return false; }
float subsampleT(float t) { return t; }
bool composite(inout vec4 I, vec3 rgb, float tfa, float a, int k) {
    float w = (1.0 - I.a) * a;
    I += vec4(rgb * w, w);
    return true;
}
#endif
