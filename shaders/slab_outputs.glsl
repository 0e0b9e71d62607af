// The slab pass's outputs (slab.frag): the colour, and the chunk's seeds to their own target or,
// with MERGE_SEEDS, merged into S here (halo_merge.frag's max, S read and written at this texel
// only) with the tiles where S grew marked; with TILE_TERMINATION the tiles still below the tile
// termination opacity marked (SlabPass.h).
layout(location = 0) out vec4 oColor;
layout(location = 1) out vec4 oSeed[HALO_GROUPS];  // the chunk's seeds, or with MERGE_SEEDS the new S
#ifdef MERGE_SEEDS
layout(binding = UNIT_SEED) uniform HALO_IMAGE uSeed;
layout(std430, binding = BUFFER_DIRTY_TILES) buffer DirtyTiles { uint dirty[]; };
#endif
#ifdef TILE_TERMINATION
layout(std430, binding = BUFFER_OPEN_TILES) buffer OpenTiles { uint open[]; };
uniform float uTileTermination;
#endif

void writeOutputs(ivec2 px, vec4 I, vec4 S[HALO_GROUPS]) {
    oColor = I;
    writePrevPoint();
#ifdef MERGE_SEEDS
    bool grew = false;
    for (int g = 0; g < HALO_GROUPS; ++g) {
        vec4 old = haloFetch(uSeed, px, g);
        grew = grew || any(greaterThan(S[g], old));
        oSeed[g] = max(S[g], old);
    }
    if (grew) dirty[MARK_INDEX(px)] = 1u;
#else
    for (int g = 0; g < HALO_GROUPS; ++g) oSeed[g] = S[g];
#endif
#ifdef TILE_TERMINATION
    if (I.a < uTileTermination) open[TILE_INDEX(px)] = 1u;
#endif
}
