// Folds the chunk's seeds into the cumulative seed image S (max), every group of four channels
// (HALO_GROUPS layers). Pixels where S does not grow are discarded, so an occlusion query around
// this pass tells whether S changed at all; when it did not, the next generation (which depends
// on S alone) is skipped by conditional rendering. S is read and written at the same texel by
// the same invocation (allowed after a glTextureBarrier). Every square of SEED_MARK pixels where S
// grows is marked in the dirty buffer: the next generation redraws only those tiles and their neighbours
// within the halos' reach.
#include "halo_images.glsl"
layout(binding = UNIT_CHUNK_SEED) uniform HALO_IMAGE uChunkSeed;
layout(binding = UNIT_SEED) uniform HALO_IMAGE uSeed;
layout(std430, binding = BUFFER_DIRTY_TILES) buffer DirtyTiles { uint dirty[]; };
uniform int uTilesX;  // tiles in a row
layout(location = 0) out vec4 oSeed[HALO_GROUPS];
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    bool grows = false;
    vec4 c[HALO_GROUPS], s[HALO_GROUPS];
    for (int g = 0; g < HALO_GROUPS; ++g) {
        c[g] = haloFetch(uChunkSeed, px, g);
        s[g] = haloFetch(uSeed, px, g);
        grows = grows || any(greaterThan(c[g], s[g]));
    }
    if (!grows) discard;
    dirty[MARK_INDEX(px)] = 1u;
    for (int g = 0; g < HALO_GROUPS; ++g) oSeed[g] = max(c[g], s[g]);
}
