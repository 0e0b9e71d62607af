// The tile lists of a frame with halos, built on the GPU (GpuTileLists.h; docs/halo-pipeline.md,
// "Tile lists on the GPU"): the CPU path's SlabPass::updateTermination and
// HaloPasses::buildTiles / grownTiles, stage by stage (STAGE, one program each: llvmpipe runs
// every branch of a program, masked). A list is a DrawArraysIndirectCommand (its count appended
// to with atomics; its first vertex at list x capacity) and the tiles' point centres.
// The order of a list's tiles depends on the atomics; the tiles do not overlap, so the image
// does not.
#define STAGE_MARK_ROWS 1  // per mark: the distance along its row to the nearest marked square
#define STAGE_GEN_TILES 2  // per tile: the distance to the nearest mark; the generation's lists
#define STAGE_UNION 3      // per tile: a list of the tiles whose history holds either of two bits
#define STAGE_OPAQUE 4     // per tile: drawn last chunk with no open pixel -> opaque
#define STAGE_ERODE_ROWS 5 // per tile: every tile within the reach along its row opaque
#define STAGE_SLAB 6       // per tile: stopped (the erosion, along the column); the chunk's list
// A reduced field (HaloPasses::buildTilesScaled): the passes draw field tiles, the update frame tiles.
#define STAGE_SCALED_ROWS 7   // per mark row and tile column: the nearest mark along the row
#define STAGE_SCALED_TILES 8  // per tile: the passes' field tiles, the update's frame tiles, the history
#define STAGE_SCALED_WRITE 9  // per field tile: copied into the depth window (its frame tiles' reads)
layout(local_size_x = 64) in;

layout(std430, binding = BUFFER_DIRTY_TILES) buffer DirtyTiles { uint dirty[]; };
layout(std430, binding = BUFFER_OPEN_TILES) buffer OpenTiles { uint open[]; };
layout(std430, binding = BUFFER_TILE_COMMANDS) buffer Commands { uint cmd[]; };  // 4 uints a list
layout(std430, binding = BUFFER_TILE_POINTS) buffer Points { vec2 points[]; };
// Per tile (T of them) from these offsets, in uints: opaque, opaque along the row, drawn by the
// last chunk, the slice range (2 ints), the generation history (uHistWords a tile); then the
// marks' distances along their rows.
layout(std430, binding = BUFFER_TILE_STATE) buffer State { uint state[]; };
// Stopped (T), then a count per chunk (tiles drawn) and per generation (tiles its last pass drew).
layout(std430, binding = BUFFER_TILE_STATS) buffer Stats { uint stats[]; };

uniform int uTilesX, uTilesY;
uniform int uCapacity;       // tiles a list holds (T)
uniform vec2 uPointScale;    // 2 / the frame in whole tiles (pixels)
uniform int uHistWords;
uniform int uGrowMax;        // marks: the greatest reach asked for

int tileCount() { return uTilesX * uTilesY; }
#define OFF_OPAQUE 0
#define OFF_ROW (tileCount())
#define OFF_DRAWN (2 * tileCount())
#define OFF_RANGE (3 * tileCount())
#define OFF_HIST (5 * tileCount())
#define OFF_MARKS ((5 + uHistWords) * tileCount())

void append(int list, int tile) {
    uint k = atomicAdd(cmd[4 * list], 1u);
    uint at = uint(list * uCapacity) + k;
    ivec2 t = ivec2(tile % uTilesX, tile / uTilesX);
    points[at] = vec2(t * GENERATION_TILE + GENERATION_TILE / 2) * uPointScale - 1.0;
}
bool histBit(int tile, int bit) {
    if (bit < 0) return false;
    return ((state[OFF_HIST + tile * uHistWords + bit / 32] >> uint(bit % 32)) & 1u) != 0u;
}

#if STAGE == STAGE_MARK_ROWS
void main() {
    int mx = 2 * uTilesX, n = mx * 2 * uTilesY, i = int(gl_GlobalInvocationID.x);
    if (i >= n) return;
    int x = i % mx, row = i - x, d = uGrowMax + 1;
    for (int dx = -uGrowMax; dx <= uGrowMax; ++dx) {
        int xx = x + dx;
        if (xx >= 0 && xx < mx && dirty[row + xx] != 0u) d = min(d, abs(dx));
    }
    state[OFF_MARKS + i] = uint(d);
}
#elif STAGE == STAGE_GEN_TILES || STAGE == STAGE_UNION || STAGE == STAGE_SCALED_TILES || STAGE == STAGE_SCALED_WRITE
uniform int uLists;            // generation lists: pass i's in list uFirstList + i
uniform int uFirstList;
uniform int uGrow[MAX_TILE_PASSES + 1];  // the reach of each, in marks
uniform int uUpdateList, uUpdateGrow;    // the update's
uniform int uGenStat;          // where this generation's count goes in stats
uniform ivec2 uApplyBits;      // the history bits a list of the tiles to apply holds (-1: none)
uniform int uApplyList;
uniform int uWriteBits;        // the tiles whose history's lowest uWriteBits bits hold one
uniform int uWriteList;
// The update's list and the history: bit k, whether the tile was in the update's list k
// generations ago.
void pushHistory(int tile, bool update) {
    if (update) append(uUpdateList, tile);
    uint carry = update ? 1u : 0u;
    for (int w = 0; w < uHistWords; ++w) {
        uint h = state[OFF_HIST + tile * uHistWords + w];
        state[OFF_HIST + tile * uHistWords + w] = (h << 1) | carry;
        carry = h >> 31;
    }
}
// Whether the depth window's slot takes the tile (its history's lowest uWriteBits bits).
bool writes(int tile) {
    bool write = false;
    for (int b = 0; b < uWriteBits; ++b) write = write || histBit(tile, b);
    return write;
}
#if STAGE == STAGE_SCALED_TILES || STAGE == STAGE_SCALED_WRITE
#include "tile_lists_scaled.glsl"
#endif
void main() {
    int tile = int(gl_GlobalInvocationID.x);
    if (tile >= tileCount()) return;
#if STAGE == STAGE_GEN_TILES
    int tx = tile % uTilesX, ty = tile / uTilesX, mx = 2 * uTilesX, my = 2 * uTilesY;
    int d = uGrowMax + 1;
    for (int y = 2 * ty; y < 2 * ty + 2; ++y)
        for (int x = 2 * tx; x < 2 * tx + 2; ++x) {
            for (int dy = -uGrowMax; dy <= uGrowMax; ++dy) {
                int yy = y + dy;
                if (yy >= 0 && yy < my) d = min(d, max(abs(dy), int(state[OFF_MARKS + yy * mx + x])));
            }
            dirty[y * mx + x] = 0u;  // read by the last stage only
        }
    for (int k = 0; k < uLists; ++k)
        if (d <= uGrow[k]) append(uFirstList + k, tile);
    if (uLists > 0 && d <= uGrow[uLists - 1]) atomicAdd(stats[uGenStat], 1u);
    bool update = d <= uUpdateGrow;
    pushHistory(tile, update);
    if (writes(tile)) append(uWriteList, tile);
#elif STAGE == STAGE_SCALED_TILES
    scaledTiles(tile);
#elif STAGE == STAGE_SCALED_WRITE
    scaledWrite(tile);
    return;  // per field tile: the apply list is the frame tiles'
#endif
    if (histBit(tile, uApplyBits.x) || histBit(tile, uApplyBits.y)) append(uApplyList, tile);
}
#elif STAGE == STAGE_SCALED_ROWS
#include "tile_lists_scaled.glsl"
void main() { scaledRows(int(gl_GlobalInvocationID.x)); }
#elif STAGE == STAGE_OPAQUE
uniform ivec4 uRect;  // x0, y0, x1, y1: a tile must lie inside (outside no pixel is drawn)
uniform ivec2 uSize;
void main() {
    int tile = int(gl_GlobalInvocationID.x);
    if (tile >= tileCount()) return;
    int x = tile % uTilesX, y = tile / uTilesX, T = GENERATION_TILE;
    bool inside = x * T >= uRect.x && y * T >= uRect.y && min(uSize.x, (x + 1) * T) <= uRect.z &&
                  min(uSize.y, (y + 1) * T) <= uRect.w;
    if (state[OFF_DRAWN + tile] != 0u && open[tile] == 0u && inside) state[OFF_OPAQUE + tile] = 1u;
    open[tile] = 0u;
}
#elif STAGE == STAGE_ERODE_ROWS
uniform int uReach;  // tiles
void main() {
    int tile = int(gl_GlobalInvocationID.x);
    if (tile >= tileCount()) return;
    int x = tile % uTilesX, row = tile - x;
    bool all = true;
    for (int dx = -uReach; dx <= uReach; ++dx) {
        int xx = x + dx;
        if (xx >= 0 && xx < uTilesX) all = all && state[OFF_OPAQUE + row + xx] != 0u;
    }
    state[OFF_ROW + tile] = all ? 1u : 0u;
}
#elif STAGE == STAGE_SLAB
uniform int uReach;  // tiles; -1: no tile termination
uniform int uFirst, uLast;  // the chunk's planes
uniform int uChunkStat;     // where its count goes in stats
void main() {
    int tile = int(gl_GlobalInvocationID.x);
    if (tile >= tileCount()) return;
    int x = tile % uTilesX, y = tile / uTilesX;
    bool stopped = uReach >= 0;
    for (int dy = -uReach; dy <= uReach; ++dy) {
        int yy = y + dy;
        if (yy >= 0 && yy < uTilesY) stopped = stopped && state[OFF_ROW + yy * uTilesX + x] != 0u;
    }
    if (uReach >= 0) stats[tile] = stopped ? 1u : 0u;
    bool draw = int(state[OFF_RANGE + 2 * tile]) <= uLast && int(state[OFF_RANGE + 2 * tile + 1]) >= uFirst && !stopped;
    state[OFF_DRAWN + tile] = draw ? 1u : 0u;
    if (draw) {
        append(0, tile);
        atomicAdd(stats[uChunkStat], 1u);
    }
}
#endif
