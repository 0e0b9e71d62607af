// Folds the chunk's seeds into the cumulative seed image S (max). Pixels where S does not grow
// are discarded, so an occlusion query around this pass tells whether S changed at all; when it
// did not, the next generation (which depends on S alone) is skipped by conditional rendering.
// S is read and written at the same texel by the same invocation (allowed after a
// glTextureBarrier). Every tile where S grows is marked in the dirty-tile buffer: the next
// generation redraws only those tiles and their neighbours within the halos' reach.
layout(binding = UNIT_CHUNK_SEED) uniform sampler2D uChunkSeed;
layout(binding = UNIT_SEED) uniform sampler2D uSeed;
layout(std430, binding = BUFFER_DIRTY_TILES) buffer DirtyTiles { uint dirty[]; };
uniform int uTilesX;  // tiles in a row
layout(location = 0) out vec4 oSeed;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 c = texelFetch(uChunkSeed, px, 0);
    vec4 s = texelFetch(uSeed, px, 0);
    if (all(lessThanEqual(c, s))) discard;
    dirty[(px.y / GENERATION_TILE) * uTilesX + px.x / GENERATION_TILE] = 1u;
    oSeed = max(c, s);
}
