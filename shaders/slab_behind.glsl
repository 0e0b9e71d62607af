// Seeds behind the colour termination (slab.frag; HALOS; docs/halo-pipeline.md, "Colour
// termination"): once a pixel is uColorTermination opaque, what its later samples would add lies
// behind that opacity (at most 1 - it of a channel), so they are neither shaded nor composited,
// but hidden structures still seed halos. seedsBehind takes the rest of the chunk's slice
// samples as the sample loop would for its seeds: the value, the transfer function's opacity with
// the labels (seedOpacityAt: no colour, no volume colours, no label tint), the gradient, and
// seedSample with the same crossings' state, so the seeds are those of a ray that colours on.
// Without halos the rays stop there, and there is nothing to seed.
#ifdef HALOS
// Slice samples k..kb of the chunk, seeds only.
void seedsBehind(inout Crossings x, Ray r, int k, int kb, inout vec4 S[HALO_GROUPS]) {
    // do-while behind a test: a for loop ran its body once more, masked, before it left.
    if (k <= kb) {
        do {
            float t = sliceT(r, k);
            vec3 p = r.ot + t * r.dt;
            float f = sampleValue(p);
            mat3x4 lGrad[HALO_GROUPS];
            float tfa = seedOpacityAt(p, f, lGrad);
            seedSample(x, r, k, t, f, tfa, uAxes * gradientAt(p), lGrad, S);
        } while (++k <= kb);
    }
}
#else
void seedsBehind(inout Crossings x, Ray r, int k, int kb, inout vec4 S[HALO_GROUPS]) {}
#endif
