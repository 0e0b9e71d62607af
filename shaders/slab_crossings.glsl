// Seed crossings (slab.frag; SEED_CROSSINGS; docs/halo-pipeline.md, "Seed crossings"): seeds
// also where the gradient turns across the ray between two consecutive seed points, and
// seedSample, the seeds a slice sample leaves: with the crossings (their sub-steps too,
// SEED_SUBSTEPS), else at the sample and its sub-steps (slab_substeps.glsl). PREV_POINT: the
// crossings' previous point kept from the last chunk, uPrevPoint.
#if defined(HALOS) && defined(SEED_CROSSINGS)
// Seed crossings (docs/halo-pipeline.md): the inputs of a slice sample's seed, kept for the
// crossing between it and the next slice's sample.
struct SeedPoint {
    vec4 hv[HALO_GROUPS], hp[HALO_GROUPS];
    vec3 g;    // world gradient
    float gv;  // its component along the ray, g.v (each point's once: a crossing reads two)
    float cut;
};
// Where the gradient's component along the ray changes sign between two consecutive slice
// samples, the contour term (1 - |n.v|)^beta peaks in between, where the samples miss it: the
// seed there, from the inputs of the two interpolated linearly to the crossing (where the
// interpolated gradient is perpendicular to the ray). Channels seeded by their labels' edges
// are left to the samples.
void seedCrossing(SeedPoint a, SeedPoint b, vec3 dWorld, inout vec4 S[HALO_GROUPS]) {
    float da = a.gv, db = b.gv;
    if (!(da * db < 0.0)) return;
    float u = da / (da - db);
    vec4 hv[HALO_GROUPS], hp[HALO_GROUPS];
    for (int g = 0; g < HALO_GROUPS; ++g) {
        hv[g] = mix(a.hv[g], b.hv[g], u);
        hp[g] = mix(a.hp[g], b.hp[g], u);
    }
    float cut = mix(a.cut, b.cut, u);
    if (!(cut > 0.0) || !canSeed(hv, hp)) return;
#ifdef LABEL_MASK
    vec4 s[HALO_GROUPS];
    for (int g = 0; g < HALO_GROUPS; ++g) s[g] = vec4(0.0);
    seedAt(hv, hp, mix(a.g, b.g, u), dWorld, cut, true, s);
    for (int j = 0; j < CHANNELS; ++j)
        if (((LABEL_MASK >> j) & 1) != 0) s[j >> 2][j & 3] = 0.0;
    for (int g = 0; g < HALO_GROUPS; ++g) S[g] = max(S[g], s[g]);
#else
    seedAt(hv, hp, mix(a.g, b.g, u), dWorld, cut, true, S);
#endif
}
// The seed inputs at texture point p (world point pWorld, ray parameter t) of a point that seeds
// without being composited: the last chunk's sample, a seed sub-step. lGrad as in classifiedAt.
SeedPoint seedPointAt(vec3 p, vec3 pWorld, float t, vec3 dWorld, out mat3x4 lGrad[HALO_GROUPS]) {
    SeedPoint s;
    float f = sampleValue(p);
    valueInfluence(f, seedOpacityAt(p, f, lGrad), s.hv);
    positionInfluence(pWorld, s.hp);
    s.g = uAxes * gradientAt(p);
    s.gv = dot(s.g, dWorld);
    s.cut = cutWeight(t);
    return s;
}
#ifdef PREV_POINT
// The value and world gradient of the pixel's last slice sample so far, read and written at this
// texel only: the next chunk's first crossing starts from it, instead of sampling the volume and
// the gradients there again.
layout(binding = UNIT_PREV_POINT) uniform sampler2D uPrevPoint;
layout(location = 1 + HALO_GROUPS) out vec4 oPrevPoint;
vec4 gPrevPoint;
void readPrevPoint(ivec2 px) { gPrevPoint = texelFetch(uPrevPoint, px, 0); }
void writePrevPoint() { oPrevPoint = gPrevPoint; }
// seedPointAt of a point whose value f and world gradient g are known (the last chunk's sample).
SeedPoint seedPointOf(float f, vec3 g, vec3 p, vec3 pWorld, float t, vec3 dWorld) {
    SeedPoint s;
    mat3x4 lGrad[HALO_GROUPS];
    valueInfluence(f, seedOpacityAt(p, f, lGrad), s.hv);
    positionInfluence(pWorld, s.hp);
    s.g = g;
    s.gv = dot(g, dWorld);
    s.cut = cutWeight(t);
    return s;
}
#else
void readPrevPoint(ivec2 px) {}
void writePrevPoint() {}
#endif
SeedPoint gPrev;  // the seed point before the next one along the ray, where gHasPrev
bool gHasPrev;
// The previous slice's sample, for the crossing between it and the chunk's first: the last
// chunk's, taken again here (its seed inputs only).
void crossingsBegin(int ka) {
    gHasPrev = ka > gRay.kFirst;
    if (gHasPrev) {
        float t = sliceT(ka - 1);
#ifdef PREV_POINT
        gPrev = seedPointOf(gPrevPoint.x, gPrevPoint.yzw, gRay.ot + t * gRay.dt, gRay.oWorld + t * gRay.dWorld, t, gRay.dWorld);
#else
        mat3x4 lG[HALO_GROUPS];
        gPrev = seedPointAt(gRay.ot + t * gRay.dt, gRay.oWorld + t * gRay.dWorld, t, gRay.dWorld, lG);
#endif
    }
}
// Seed sub-steps on the segment from the previous point to the sample at t, in ray order, each a
// seed point of its own: the crossings are looked for between every two consecutive points, so
// pairs of sign changes within a slice step are not missed.
void crossingSubsteps(float t, inout vec4 S[HALO_GROUPS]) {
#if SEED_SUBSTEPS > 1
    if (gHasPrev) {
        for (int i = 1; i < SEED_SUBSTEPS; ++i) {
            float ts = t - (1.0 - float(i) / float(SEED_SUBSTEPS)) * uStep / gRay.c;
            mat3x4 lGs[HALO_GROUPS];
            SeedPoint sp = seedPointAt(gRay.ot + ts * gRay.dt, gRay.oWorld + ts * gRay.dWorld, ts, gRay.dWorld, lGs);
            if (sp.cut > 0.0 && canSeed(sp.hv, sp.hp)) SEEDS(sp.hv, sp.hp, sp.g, gRay.dWorld, lGs, sp.cut, S);
            seedCrossing(gPrev, sp, gRay.dWorld, S);
            gPrev = sp;
        }
    }
#endif
}
// The seeds of slice sample k at t (value f, h_v, h_p, world gradient g) and of the crossings
// before it.
void sampleSeeds(int k, float t, float f, vec4 hv[HALO_GROUPS], vec4 hp[HALO_GROUPS], vec3 g, mat3x4 lGrad[HALO_GROUPS],
                 inout vec4 S[HALO_GROUPS]) {
    SeedPoint cur;
    cur.hv = hv;
    cur.hp = hp;
    cur.g = g;
    cur.gv = dot(g, gRay.dWorld);
    // At every sample, also where it cannot seed: taking it only where a seed or a crossing
    // needs it made no measurable difference (halo-bench table1, 256^2, M 4, two rounds).
    cur.cut = cutWeight(t);
    crossingSubsteps(t, S);
    if (cur.cut > 0.0 && canSeed(hv, hp)) SEEDS(hv, hp, g, gRay.dWorld, lGrad, cur.cut, S);
    if (gHasPrev) seedCrossing(gPrev, cur, gRay.dWorld, S);
    gPrev = cur;
    gHasPrev = true;
#ifdef PREV_POINT
    gPrevPoint = vec4(f, g);
#endif
}
#else
void readPrevPoint(ivec2 px) {}
void writePrevPoint() {}
void crossingsBegin(int ka) {}
#ifdef HALOS
void sampleSeeds(int k, float t, float f, vec4 hv[HALO_GROUPS], vec4 hp[HALO_GROUPS], vec3 g, mat3x4 lGrad[HALO_GROUPS],
                 inout vec4 S[HALO_GROUPS]) {
    if (canSeed(hv, hp)) {
        float cut = cutWeight(t);
        if (cut > 0.0) SEEDS(hv, hp, g, gRay.dWorld, lGrad, cut, S);
    }
    seedSubsteps(k, t, S);
}
#endif
#endif

// The seeds slice sample k at t leaves (value f, transfer function opacity tfa, world gradient g,
// the labels' gradients lGrad), max-ed into S; none without halos.
void seedSample(int k, float t, float f, float tfa, vec3 g, mat3x4 lGrad[HALO_GROUPS], inout vec4 S[HALO_GROUPS]) {
#ifdef HALOS
    vec4 hv[HALO_GROUPS], hp[HALO_GROUPS];
    valueInfluence(f, tfa, hv);
    positionInfluence(gRay.oWorld + t * gRay.dWorld, hp);
    sampleSeeds(k, t, f, hv, hp, g, lGrad, S);
#endif
}
