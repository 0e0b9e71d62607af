// Label seeds (slab.frag; LABEL_MASK, bit j: halo j's seeds weighted by its label influence):
// SEEDS, the seeds at a point, is seedAt without them.
#if defined(HALOS) && defined(LABEL_MASK)
// The seed of a channel limited to labels: the edges of its label influence h_l seed it, not the
// data's (docs/halo-pipeline.md, "Label influence"): edge term min(1, |grad h_l|) times the
// contour term of h_l's own normal. gl is the world gradient of channel j's h_l.
float labelSeedAt(int j, float hv, float hp, vec3 gl, vec3 dWorld) {
    float gm = length(gl);
    if (!(gm > GRADIENT_EPSILON)) return 0.0;
    vec3 n = -gl / gm;
    float hd = directionInfluence(j >> 2, directionCoord(true, uWorldToEye * n))[j & 3];
    float edge = min(1.0, gm) * guardedPow(1.0 - abs(dot(n, dWorld)), uHaloBeta[j >> 2][j & 3]);
    return clamp(hv * hd * hp * edge, 0.0, 1.0);
}
// seedAt with the label channels' seeds from their h_l (hGrad: index-axis gradients).
void seedsWithLabels(vec4 hv[HALO_GROUPS], vec4 hp[HALO_GROUPS], vec3 g, vec3 dWorld, mat3x4 hGrad[HALO_GROUPS], float cut,
                     inout vec4 S[HALO_GROUPS]) {
    vec4 s[HALO_GROUPS];
    for (int gi = 0; gi < HALO_GROUPS; ++gi) s[gi] = vec4(0.0);
    seedAt(hv, hp, g, dWorld, 1.0, false, s);
    for (int j = 0; j < CHANNELS; ++j)
        if (((LABEL_MASK >> j) & 1) != 0) {
            int gi = j >> 2, c = j & 3;
            vec3 gl = uAxes * (vec3(hGrad[gi][0][c], hGrad[gi][1][c], hGrad[gi][2][c]) * (2.0 * uGradAxis));
            s[gi][c] = labelSeedAt(j, hv[gi][c], hp[gi][c], gl, dWorld);
        }
    for (int gi = 0; gi < HALO_GROUPS; ++gi) S[gi] = max(S[gi], s[gi] * cut);
}
#define SEEDS(hv, hp, g, dWorld, hGrad, cut, S) seedsWithLabels(hv, hp, g, dWorld, hGrad, cut, S)
#else
#define SEEDS(hv, hp, g, dWorld, hGrad, cut, S) seedAt(hv, hp, g, dWorld, cut, false, S)
#endif
