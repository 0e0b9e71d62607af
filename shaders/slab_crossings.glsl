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
// The crossings' state along the ray: the seed point before the next one, where hasPrev.
struct Crossings {
    SeedPoint prev;
    bool hasPrev;
};
// The previous slice's sample, for the crossing between it and the chunk's first: the last
// chunk's, taken again here (its seed inputs only).
Crossings crossingsBegin(Ray r, int ka) {
    Crossings x;
    x.hasPrev = ka > r.kFirst;
    if (x.hasPrev) {
        float t = sliceT(r, ka - 1);
#ifdef PREV_POINT
        x.prev = seedPointOf(gPrevPoint.x, gPrevPoint.yzw, r.ot + t * r.dt, r.oWorld + t * r.dWorld, t, r.dWorld);
#else
        mat3x4 lG[HALO_GROUPS];
        x.prev = seedPointAt(r.ot + t * r.dt, r.oWorld + t * r.dWorld, t, r.dWorld, lG);
#endif
    }
    return x;
}
// Seed sub-steps on the segment from the previous point to the sample at t, in ray order, each a
// seed point of its own: the crossings are looked for between every two consecutive points, so
// pairs of sign changes within a slice step are not missed.
void crossingSubsteps(inout Crossings x, Ray r, float t, inout vec4 S[HALO_GROUPS]) {
#if SEED_SUBSTEPS > 1
    if (x.hasPrev) {
        for (int i = 1; i < SEED_SUBSTEPS; ++i) {
            float ts = t - (1.0 - float(i) / float(SEED_SUBSTEPS)) * uStep / r.c;
            mat3x4 lGs[HALO_GROUPS];
            SeedPoint sp = seedPointAt(r.ot + ts * r.dt, r.oWorld + ts * r.dWorld, ts, r.dWorld, lGs);
            if (sp.cut > 0.0 && canSeed(sp.hv, sp.hp)) SEEDS(sp.hv, sp.hp, sp.g, r.dWorld, lGs, sp.cut, S);
            seedCrossing(x.prev, sp, r.dWorld, S);
            x.prev = sp;
        }
    }
#endif
}
// The seeds of slice sample k at t (value f, h_v, h_p, world gradient g) and of the crossings
// before it.
void sampleSeeds(inout Crossings x, Ray r, int k, float t, float f, vec4 hv[HALO_GROUPS], vec4 hp[HALO_GROUPS], vec3 g,
                 mat3x4 lGrad[HALO_GROUPS], inout vec4 S[HALO_GROUPS]) {
    SeedPoint cur;
    cur.hv = hv;
    cur.hp = hp;
    cur.g = g;
    cur.gv = dot(g, r.dWorld);
    // At every sample, also where it cannot seed: taking it only where a seed or a crossing
    // needs it made no measurable difference (halo-bench table1, 256^2, M 4, two rounds).
    cur.cut = cutWeight(t);
    crossingSubsteps(x, r, t, S);
    if (cur.cut > 0.0 && canSeed(hv, hp)) SEEDS(hv, hp, g, r.dWorld, lGrad, cur.cut, S);
    if (x.hasPrev) seedCrossing(x.prev, cur, r.dWorld, S);
    x.prev = cur;
    x.hasPrev = true;
#ifdef PREV_POINT
    gPrevPoint = vec4(f, g);
#endif
}
#else
void readPrevPoint(ivec2 px) {}
void writePrevPoint() {}
struct Crossings {
    bool hasPrev;
};
Crossings crossingsBegin(Ray r, int ka) {
    Crossings x;
    x.hasPrev = false;
    return x;
}
#ifdef HALOS
void sampleSeeds(inout Crossings x, Ray r, int k, float t, float f, vec4 hv[HALO_GROUPS], vec4 hp[HALO_GROUPS], vec3 g,
                 mat3x4 lGrad[HALO_GROUPS], inout vec4 S[HALO_GROUPS]) {
    if (canSeed(hv, hp)) {
        float cut = cutWeight(t);
        if (cut > 0.0) SEEDS(hv, hp, g, r.dWorld, lGrad, cut, S);
    }
    seedSubsteps(r, k, t, S);
}
#endif
#endif

// The seeds slice sample k at t leaves (value f, transfer function opacity tfa, world gradient g,
// the labels' gradients lGrad), max-ed into S; none without halos.
void seedSample(inout Crossings x, Ray r, int k, float t, float f, float tfa, vec3 g, mat3x4 lGrad[HALO_GROUPS],
                inout vec4 S[HALO_GROUPS]) {
#ifdef HALOS
    vec4 hv[HALO_GROUPS], hp[HALO_GROUPS];
    valueInfluence(f, tfa, hv);
    positionInfluence(r.oWorld + t * r.dWorld, hp);
    sampleSeeds(x, r, k, t, f, hv, hp, g, lGrad, S);
#endif
}
