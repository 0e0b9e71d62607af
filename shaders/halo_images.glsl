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
// The tile (of GENERATION_TILE pixels, uTilesX of them in a row) pixel px lies in: the index of
// its mark in the dirty and open tile buffers.
#define TILE_INDEX(px) (((px).y / GENERATION_TILE) * uTilesX + (px).x / GENERATION_TILE)
#endif
