// Seed sub-steps without crossings (slab.frag; SEED_SUBSTEPS, seed samples a slice step, more
// than 1): more seed samples within a slice's segment (offsets (i + 0.5) / n - 0.5 of a slice
// step; the centre is the slice sample itself when n is odd), so thin contours are not missed
// between slices. The first and last slice of the ray keep to their inner half, inside the
// clipped segment. With SEED_CROSSINGS the sub-steps are seed points of the crossings
// (slab_crossings.glsl, crossingSubsteps).
#if defined(HALOS) && SEED_SUBSTEPS > 1 && !defined(SEED_CROSSINGS)
void seedSubsteps(Ray r, int k, float t, inout vec4 S[HALO_GROUPS]) {
    for (int i = 0; i < SEED_SUBSTEPS; ++i) {
        float off = (float(i) + 0.5) / float(SEED_SUBSTEPS) - 0.5;
        if (abs(off) < SUBSTEP_CENTRE || (k == r.kFirst && off < 0.0) || (k == r.kLast && off > 0.0)) continue;
        float ts = t + off * uStep / r.c;
        vec3 ps = r.ot + ts * r.dt;
        float fs = sampleValue(ps);
        mat3x4 lGs[HALO_GROUPS];
        vec4 hvs[HALO_GROUPS], hps[HALO_GROUPS];
        valueInfluence(fs, seedOpacityAt(ps, fs, lGs), hvs);
        positionInfluence(r.oWorld + ts * r.dWorld, hps);
        if (!canSeed(hvs, hps)) continue;
        float cuts = cutWeight(ts);
        if (cuts > 0.0) SEEDS(hvs, hps, uAxes * gradientAt(ps), r.dWorld, lGs, cuts, S);
    }
}
#else
void seedSubsteps(Ray r, int k, float t, inout vec4 S[HALO_GROUPS]) {}
#endif
