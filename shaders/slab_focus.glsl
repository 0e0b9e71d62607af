// Focus (slab.frag; FOCUS with FOCUS_MASK, bit j: channel j has a focus point): the position
// influence h_p, 1 inside a channel's focus sphere fading to 0 over its transition, and 1
// everywhere for the channels without one.
#ifdef FOCUS
uniform vec4 uFocus[MAX_HALOS];    // per channel: xyz focus point (world mm), w radius
uniform vec4 uFocusTransition[HALO_GROUPS];
// Channel j's focus weight (a channel of FOCUS_MASK) at world point pw.
float focusWeight(int j, vec3 pw) {
    float r = length(pw - uFocus[j].xyz);
    float tr = uFocusTransition[j >> 2][j & 3];
    if (!(tr > 0.0)) return r <= uFocus[j].w ? 1.0 : 0.0;
    float t = clamp((r - uFocus[j].w) / tr, 0.0, 1.0);
    return 1.0 - t * t * (3.0 - 2.0 * t);
}
#endif
// h_p of every group's halos at world position pw.
void positionInfluence(vec3 pw, out vec4 hp[HALO_GROUPS]) {
    for (int g = 0; g < HALO_GROUPS; ++g) {
        hp[g] = vec4(1.0);
    }
#ifdef FOCUS
    // Only the channels with a focus (FOCUS_MASK, bit j), each with a constant channel.
#define FOCUS_CHANNEL(j) if (((FOCUS_MASK >> (j)) & 1) != 0) hp[(j) >> 2][(j) & 3] = focusWeight(j, pw);
    EACH_CHANNEL(FOCUS_CHANNEL)
#endif
}
