// Seeding (slab.frag, Section 3.1; HALOS): a halo's seed at a point is its value influence h_v,
// its direction influence h_d and its position influence h_p (slab_focus.glsl) times the edge
// term of the gradient and the contour term of the normal against the ray, capped
// (docs/halo-pipeline.md, "Seed"). Feature defines: HV_TEXTURE and HD_TEXTURE (h_v and h_d from
// tables, else 1 and the mean), LINKED_MASK (bit j: channel j's h_v follows the transfer
// function's opacity), WHOLE_BETA_MASK (edgeTerm), OCC_MASK and EMI_MASK (the active channels).
#ifdef HALOS
#define CHANNELS (4 * HALO_GROUPS)
layout(binding = UNIT_HV) uniform HALO_LUT uHv;      // h_v of each group's four halos
layout(binding = UNIT_HD) uniform HALO_LUT uHd;      // h_d of each group's four halos over a full turn
uniform mat3 uWorldToEye;
uniform float uTfMaxAlphaInv;
// Per group of four channels:
uniform vec4 uHaloAlpha[HALO_GROUPS];
uniform vec4 uHaloBeta[HALO_GROUPS];
uniform vec4 uLogGradScale[HALO_GROUPS];  // log2 of the seeds' gradient scales
uniform vec4 uGradScale[HALO_GROUPS];     // the seeds' gradient scales
uniform vec4 uHdMean[HALO_GROUPS];
uniform ivec4 uWholeBeta[HALO_GROUPS];  // a channel of WHOLE_BETA_MASK: its beta, 1 to 64
// h_v of every group's halos at value f (the transfer function's opacity tfa for linked ones).
void valueInfluence(float f, float tfa, out vec4 hv[HALO_GROUPS]) {
    for (int g = 0; g < HALO_GROUPS; ++g) {
        hv[g] = vec4(1.0);
#ifdef HV_TEXTURE
        hv[g] = haloLut(uHv, (f * float(HV_SIZE - 1) + 0.5) / float(HV_SIZE), g);
#endif
        hv[g] = mix(hv[g], vec4(tfa * uTfMaxAlphaInv), GROUP_ON(LINKED_MASK, g));
    }
}
// Whether a point can seed at all: an active channel with h_v > 0 and h_p > 0. Where it cannot,
// the seed is 0 whatever the gradient and the cut weight, which are then not computed.
bool canSeed(vec4 hv[HALO_GROUPS], vec4 hp[HALO_GROUPS]) {
    bool any_ = false;
    for (int g = 0; g < HALO_GROUPS; ++g) any_ = any_ || any(greaterThan(mix(vec4(0.0), min(hv[g], hp[g]), GROUP_ON(ACTIVE_MASK, g)), vec4(0.0)));
    return any_;
}
// Where h_d is read for an eye-space normal ne: x the coordinate in the direction tables (turns
// from +y towards +x), y 1 where it is defined and 0 where the projected normal vanishes (h_d
// takes its mean there).
vec2 directionCoord(bool hasNormal, vec3 ne) {
#ifdef HD_TEXTURE
    if (hasNormal && dot(ne.xy, ne.xy) > DIRECTION_EPSILON) return vec2(atan(ne.x, ne.y) * 0.15915494309189535, 1.0);
#endif
    return vec2(0.0);
}
// h_d of group g at direction coordinate u (directionCoord).
vec4 directionInfluence(int g, vec2 u) {
#ifdef HD_TEXTURE
    if (u.y > 0.0) return haloLut(uHd, u.x, g);
#endif
    return uHdMean[g];
}
// x^n for a whole n from 1 to 127 by squaring (n a uniform: seven squarings and selects, where a
// literal n folded to fewer, but a drag of beta through whole numbers compiled a program each).
float powWhole(float x, int n) {
    float r = 1.0;
    for (int i = 0; i < 7; ++i) {
        if (((n >> i) & 1) != 0) r *= x;
        x *= x;
    }
    return r;
}
// Channel j's edge term min(K, (gm s)^alpha (1 - ndv)^beta) at gradient magnitude gm (lg: its
// log2) and x = 1 - ndv (lc: log2 of max(x, POW_MIN_BASE)), as guardedPow(gm s, alpha)
// guardedPow(x, beta) = 2^(Ea + Eb) (docs/halo-pipeline.md, "Seed"). With alpha 1 and a whole
// beta, the product itself: gm s, and x^beta by squaring; the logarithms and the exp2 were most
// of a seed's work on llvmpipe. The two differ only below guardedPow's least value,
// 2^POW_MIN_EXPONENT, and in rounding. whole: bit j of WHOLE_BETA_MASK, set where channel j's
// beta is a whole number from 1 to 64 and alpha is 1 (the templates' 1 and 32); a literal, so the
// choice folds (read from a constant array, it did not). The power itself, uWholeBeta, is a
// uniform. At a crossing (a constant) x is 1 or 0, and its power x itself.
float edgeTerm(int j, bool whole, float gm, float lg, float x, float lc, bool crossing) {
    int g = j >> 2, c = j & 3;
    if (whole)
        return min(SEED_EDGE_CAP, max(gm * uGradScale[g][c], POW_MIN_BASE) *
                                      (crossing ? x : powWhole(max(x, POW_MIN_BASE), uWholeBeta[g][c])));
    float ea = clamp(uHaloAlpha[g][c] * max(lg + uLogGradScale[g][c], LOG2_POW_MIN_BASE), POW_MIN_EXPONENT, POW_MAX_EXPONENT);
    float eb = clamp(uHaloBeta[g][c] * lc, POW_MIN_EXPONENT, POW_MAX_EXPONENT);
    return min(SEED_EDGE_CAP, exp2(ea + eb));
}
// The seeds of every halo at one point from h_v, h_p, the world gradient g and the world ray
// direction dWorld, times the cut weight, max-ed into S. crossing (a constant): g is the gradient
// at a seed crossing (seedCrossing), perpendicular to the ray by construction, so n.v is 0 there
// (in float it was a rounding error of the order of 1e-7) and its power is not taken.
void seedAt(vec4 hv[HALO_GROUPS], vec4 hp[HALO_GROUPS], vec3 g, vec3 dWorld, float cut, bool crossing,
            inout vec4 S[HALO_GROUPS]) {
    float gm = length(g);
    bool hasNormal = gm > GRADIENT_EPSILON;
    vec3 n = hasNormal ? -g / gm : vec3(0.0);
    float ndv = !hasNormal ? 1.0 : crossing ? 0.0 : abs(dot(n, dWorld));
    vec2 hdU = directionCoord(hasNormal, uWorldToEye * n);  // one atan for every group
    // Edge term (gm s)^alpha (1 - ndv)^beta, capped (edgeTerm): the logarithms of gm and of
    // 1 - ndv are shared by the channels that need them (log2 s is a uniform; channels squaring
    // leave them unused), and only the active channels are computed.
    float lg = log2(max(gm, SMALLEST_NORMAL));
    float lc = crossing ? (hasNormal ? 0.0 : LOG2_POW_MIN_BASE) : log2(max(1.0 - ndv, POW_MIN_BASE));
    // Channel by channel with constant channels (SEED_CHANNEL), so the choice of edgeTerm's form
    // folds: written as loops over the channels, they were not unrolled once edgeTerm had two
    // forms, and llvmpipe ran both for every channel, masked (a one-halo slab 1.7x slower).
    vec4 hd[HALO_GROUPS], s[HALO_GROUPS];
    for (int g = 0; g < HALO_GROUPS; ++g) {
        hd[g] = GROUP_BITS(ACTIVE_MASK, g) != 0 ? directionInfluence(g, hdU) : vec4(0.0);
        s[g] = vec4(0.0);
    }
#define SEED_CHANNEL(j) \
    if (((ACTIVE_MASK >> (j)) & 1) != 0) \
        s[(j) >> 2][(j) & 3] = clamp(hv[(j) >> 2][(j) & 3] * hd[(j) >> 2][(j) & 3] * hp[(j) >> 2][(j) & 3] * \
                                     edgeTerm(j, ((WHOLE_BETA_MASK >> (j)) & 1) != 0, gm, lg, 1.0 - ndv, lc, crossing), 0.0, 1.0);
    EACH_CHANNEL(SEED_CHANNEL)
    for (int g = 0; g < HALO_GROUPS; ++g) S[g] = max(S[g], s[g] * cut);
}
#endif
