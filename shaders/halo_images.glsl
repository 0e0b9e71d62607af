// How the halo images (A, S, the chunk's seeds, the field targets, the depth window) and the h_v
// and h_d tables are read. A frame of more than one group of four halo channels keeps them in
// array textures, one layer a group (HALO_LAYERED, set by the renderer); a frame of one group in
// plain 2D and 1D textures, which software rasterisers address with fewer operations a fetch.
#ifndef HALO_IMAGES_GLSL
#define HALO_IMAGES_GLSL
#ifdef HALO_LAYERED
#define HALO_IMAGE sampler2DArray
#define HALO_LUT sampler1DArray
#define haloFetch(t, q, g) texelFetch(t, ivec3(q, g), 0)
#define haloSample(t, uv, g) texture(t, vec3(uv, float(g)))
#define haloLut(t, x, g) texture(t, vec2(x, float(g)))
#else
#define HALO_IMAGE sampler2D
#define HALO_LUT sampler1D
#define haloFetch(t, q, g) texelFetch(t, q, 0)
#define haloSample(t, uv, g) texture(t, uv)
#define haloLut(t, x, g) texture(t, x)
#endif
#define haloSize(t) textureSize(t, 0).xy
// M(j) for every channel j of the frame's groups, written out with constant channels: llvmpipe
// did not unroll loops over the channels whose bodies were large or had two forms, and then ran
// every channel's work, masked (the update's composite, the occlusive tints, the seeds).
#if HALO_GROUPS == 1
#define EACH_CHANNEL(M) M(0) M(1) M(2) M(3)
#elif HALO_GROUPS == 2
#define EACH_CHANNEL(M) M(0) M(1) M(2) M(3) M(4) M(5) M(6) M(7)
#elif HALO_GROUPS == 3
#define EACH_CHANNEL(M) M(0) M(1) M(2) M(3) M(4) M(5) M(6) M(7) M(8) M(9) M(10) M(11)
#else
#define EACH_CHANNEL(M) M(0) M(1) M(2) M(3) M(4) M(5) M(6) M(7) M(8) M(9) M(10) M(11) M(12) M(13) M(14) M(15)
#endif
// The tile (of GENERATION_TILE pixels, uTilesX of them in a row) pixel px lies in: the index of
// its mark in the dirty and open tile buffers.
#define TILE_INDEX(px) (((px).y / GENERATION_TILE) * uTilesX + (px).x / GENERATION_TILE)
// The square of SEED_MARK pixels px lies in: the index of its mark in the dirty buffer (a row of
// GENERATION_TILE / SEED_MARK marks a tile).
#define MARK_INDEX(px) (((px).y / SEED_MARK) * (uTilesX * (GENERATION_TILE / SEED_MARK)) + (px).x / SEED_MARK)
#endif
