// Copies the tiles of one GPU tile list (tile_lists.comp) from one halo image to another, every
// layer: what glCopyImageSubData does over the runs of a CPU tile set (HaloPasses::copyRects).
// A fixed number of work groups walks the list, one tile of GENERATION_TILE^2 pixels at a time.
layout(local_size_x = GENERATION_TILE, local_size_y = GENERATION_TILE) in;
layout(std430, binding = BUFFER_TILE_COMMANDS) buffer Commands { uint cmd[]; };
layout(std430, binding = BUFFER_TILE_INDICES) buffer Indices { uint indices[]; };
#ifdef HALO_LAYERED
layout(binding = 0, COPY_FORMAT) readonly uniform image2DArray uFrom;
layout(binding = 1, COPY_FORMAT) writeonly uniform image2DArray uTo;
#define AT(p, g) ivec3(p, g)
#else
layout(binding = 0, COPY_FORMAT) readonly uniform image2D uFrom;
layout(binding = 1, COPY_FORMAT) writeonly uniform image2D uTo;
#define AT(p, g) p
#endif
uniform int uList, uCapacity, uTilesX;
uniform ivec2 uSize;
void main() {
    uint n = cmd[4 * uList];
    for (uint k = gl_WorkGroupID.x; k < n; k += gl_NumWorkGroups.x) {
        int tile = int(indices[uint(uList * uCapacity) + k]);
        ivec2 p = ivec2(tile % uTilesX, tile / uTilesX) * GENERATION_TILE + ivec2(gl_LocalInvocationID.xy);
        if (p.x >= uSize.x || p.y >= uSize.y) continue;
        for (int g = 0; g < HALO_GROUPS; ++g) imageStore(uTo, AT(p, g), imageLoad(uFrom, AT(p, g)));
    }
}
