// The occlusive halos' tint (slab.frag, Section 3.2; OCC_MASK, PROFILE_FILTER): the field so far,
// A, darkens or colours what lies behind it. The tints in channel order, rgb -> mix(rgb, c_j,
// a_j) for each, are folded into one affine map rgb * occKeep + occAdd, constant over the chunk
// (the CPU reference mixes them one by one). Without occlusive halos the map is the identity.
layout(binding = UNIT_ACCUMULATED) uniform HALO_IMAGE uAcc; // running max of the halo fields
#if OCC_MASK != 0
// Occlusive channel j's tint at the pixel (running max acc, its footprint wAcc where the
// channel's profile is filtered: FILTER_MASK, FramePlan::filterMask) folded into the affine map
// rgb * occKeep + occAdd, after the channels before it.
void occlusiveTint(int j, vec4 acc[HALO_GROUPS], vec4 wAcc[HALO_GROUPS], inout float occKeep, inout vec3 occAdd) {
    int g = j >> 2, c = j & 3;
    vec4 o = ((FILTER_MASK >> j) & 1) != 0 ? mapProfileFiltered(j, acc[g][c], wAcc[g][c]) : mapProfile(j, acc[g][c]);
    occAdd = occAdd * (1.0 - o.a) + o.rgb * o.a;
    occKeep *= 1.0 - o.a;
}
#endif
// The pixel's tint map.
void occlusiveTints(ivec2 px, out float occKeep, out vec3 occAdd) {
    occKeep = 1.0;
    occAdd = vec3(0.0);
#if OCC_MASK != 0
    vec4 acc[HALO_GROUPS], wAcc[HALO_GROUPS];
    for (int g = 0; g < HALO_GROUPS; ++g) {
        if (GROUP_BITS(OCC_MASK, g) == 0) continue;
        acc[g] = haloFetch(uAcc, px, g);
        wAcc[g] = vec4(0.0);
#ifdef PROFILE_FILTER
        if (GROUP_BITS(OCC_MASK & FILTER_MASK, g) != 0) wAcc[g] = fieldFootprint(uAcc, px, g);
#endif
    }
    // Channel by channel with constant channels, as the update's composite (halo_update.frag):
    // a loop with a test on OCC_MASK ran every channel's lookup, masked.
#define TINT(j) if (((OCC_MASK >> (j)) & 1) != 0) occlusiveTint(j, acc, wAcc, occKeep, occAdd);
    EACH_CHANNEL(TINT)
#endif
}
// rgb with the pixel's tint map applied.
vec3 tinted(vec3 rgb, float occKeep, vec3 occAdd) {
#if OCC_MASK != 0
    rgb = rgb * occKeep + occAdd;
#endif
    return rgb;
}
