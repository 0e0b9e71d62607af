// A limited generation's lists for a reduced field (tile_lists.comp, STAGE_SCALED_*;
// GpuTileLists::generationListsScaled): HaloPasses::buildTilesScaled's tiles, the same sets.
// A mark's frame pixels overlap field pixels firstField(x0) .. lastField(x1) (the box filter's
// seeds: a frame pixel straddling two field pixels counts in both); pass i redraws
// the field tiles within uGrow[i] field pixels of them, the update the frame tiles whose
// bilinear reads meet them grown by uUpdateReach. Both tests are separable (a mark row's field
// rows are the same for all its marks), so the rows stage keeps, per mark row and tile column,
// the nearest mark's gap in field pixels (the field's columns) and whether one meets the
// update's (the frame's columns), and the tiles stage takes the rows. The loops run over a
// conservative window of marks; the tests inside are exact.
uniform int uScaleQ64;             // HaloFieldLayout::scaleQ64
uniform ivec2 uFrameSize, uFieldSize;
uniform int uFieldTilesX, uFieldTilesY;
uniform vec2 uFieldPointScale;     // 2 / the field in whole tiles (pixels)
uniform int uUpdateReach;          // field pixels: the last pass's reach
#define ROW_FLAG 0x80000000u       // in a row's word: a mark of the row meets the update's column

int firstField(int x) { return (64 * x) / uScaleQ64; }      // firstFieldPixelOf (FrameSetup.h)
int lastField(int x) { return (64 * x + 63) / uScaleQ64; }  // lastFieldPixelOf
// The field pixels mark m's frame pixels overlap along an axis of frameSize pixels: [first, last].
ivec2 markSpan(int m, int frameSize) {
    return ivec2(firstField(m * SEED_MARK), lastField(min(frameSize - 1, m * SEED_MARK + SEED_MARK - 1)));
}
// The gap in field pixels between span s and field tile t's pixels (0: they meet).
int fieldGap(ivec2 s, int t, int fieldSize) {
    int a = t * GENERATION_TILE, b = min(fieldSize, a + GENERATION_TILE) - 1;
    return max(0, max(s.x - b, a - s.y));
}
// Whether frame tile t meets the frame pixels that read span s grown by uUpdateReach
// (buildTilesScaled's framePixel; the frame's edges clamp nothing that could change the test).
bool updateMeets(ivec2 s, int t, int fieldSize, int frameSize) {
    int f0 = max(0, s.x - uUpdateReach), f1 = min(fieldSize - 1, s.y + uUpdateReach);
    int p0 = f0 == 0 ? -1 : ((f0 - 1) * uScaleQ64) / 64 - 2;  // (f0 - 1) q / 64 - 2, below 0 alike
    int p1 = ((f1 + 2) * uScaleQ64 + 63) / 64 + 2;
    int a = t * GENERATION_TILE, b = min(frameSize, a + GENERATION_TILE) - 1;
    return p0 <= b && p1 >= a;
}
// The marks along an axis whose span can come within `reach` field pixels of field pixels
// [lo, hi] (a superset): spans grow by about 64 / q field pixels a frame pixel.
ivec2 fieldWindow(int lo, int hi, int reach, int marks) {
    int p0 = (max(0, lo - reach - 2) * uScaleQ64) / 64, p1 = ((hi + reach + 2) * uScaleQ64) / 64;
    return ivec2(max(0, p0 / SEED_MARK - 1), min(marks - 1, p1 / SEED_MARK + 1));
}
// The marks whose update pixels can meet frame pixels [lo, hi] (a superset).
ivec2 frameWindow(int lo, int hi, int marks) {
    int m = ((uUpdateReach + 3) * uScaleQ64) / 64 + 2 * SEED_MARK;
    return ivec2(max(0, lo - m) / SEED_MARK, min(marks - 1, (hi + m) / SEED_MARK));
}
int markCount(int frameSize) { return (frameSize + SEED_MARK - 1) / SEED_MARK; }  // marks inside the frame

void appendField(int list, int tile) {
    uint k = atomicAdd(cmd[4 * list], 1u);
    ivec2 t = ivec2(tile % uFieldTilesX, tile / uFieldTilesX);
    points[uint(list * uCapacity) + k] = vec2(t * GENERATION_TILE + GENERATION_TILE / 2) * uFieldPointScale - 1.0;
}

#if STAGE == STAGE_SCALED_ROWS
// Invocation: mark row y, tile column c (uTilesX of them; the field's are no more).
void scaledRows(int i) {
    int mx = 2 * uTilesX, c = i % uTilesX, y = i / uTilesX;
    if (y >= 2 * uTilesY) return;
    uint word = uint(uGrowMax + 1);
    if (y < markCount(uFrameSize.y)) {
        int marks = min(mx, markCount(uFrameSize.x));
        if (c < uFieldTilesX) {
            int a = c * GENERATION_TILE;
            ivec2 w = fieldWindow(a, a + GENERATION_TILE - 1, uGrowMax, marks);
            for (int x = w.x; x <= w.y; ++x)
                if (dirty[y * mx + x] != 0u)
                    word = min(word, uint(fieldGap(markSpan(x, uFrameSize.x), c, uFieldSize.x)));
        }
        int a = c * GENERATION_TILE;
        ivec2 w = frameWindow(a, min(uFrameSize.x, a + GENERATION_TILE) - 1, marks);
        bool meets = false;
        for (int x = w.x; x <= w.y && !meets; ++x)
            meets = dirty[y * mx + x] != 0u && updateMeets(markSpan(x, uFrameSize.x), c, uFieldSize.x, uFrameSize.x);
        if (meets) word |= ROW_FLAG;
    }
    state[OFF_MARKS + i] = word;
}
#endif

#if STAGE == STAGE_SCALED_TILES
// Invocation: frame tile `tile`, and field tile `tile` where there is one.
void scaledTiles(int tile) {
    int marks = markCount(uFrameSize.y);
    if (tile < uFieldTilesX * uFieldTilesY) {
        int tx = tile % uFieldTilesX, ty = tile / uFieldTilesX, a = ty * GENERATION_TILE;
        ivec2 w = fieldWindow(a, a + GENERATION_TILE - 1, uGrowMax, marks);
        int d = uGrowMax + 1;
        for (int y = w.x; y <= w.y; ++y) {
            int dy = fieldGap(markSpan(y, uFrameSize.y), ty, uFieldSize.y);
            if (dy <= uGrowMax) d = min(d, max(dy, int(state[OFF_MARKS + y * uTilesX + tx] & ~ROW_FLAG)));
        }
        for (int k = 0; k < uLists; ++k)
            if (d <= uGrow[k]) appendField(uFirstList + k, tile);
        if (uLists > 0 && d <= uGrow[uLists - 1]) atomicAdd(stats[uGenStat], 1u);
    }
    int tx = tile % uTilesX, ty = tile / uTilesX, a = ty * GENERATION_TILE;
    ivec2 w = frameWindow(a, min(uFrameSize.y, a + GENERATION_TILE) - 1, marks);
    bool update = false;
    for (int y = w.x; y <= w.y && !update; ++y)
        update = (state[OFF_MARKS + y * uTilesX + tx] & ROW_FLAG) != 0u &&
                 updateMeets(markSpan(y, uFrameSize.y), ty, uFieldSize.y, uFrameSize.y);
    int mx = 2 * uTilesX;
    for (int y = 2 * ty; y < 2 * ty + 2; ++y)
        for (int x = 2 * tx; x < 2 * tx + 2; ++x) dirty[y * mx + x] = 0u;  // the rows stage read them
    pushHistory(tile, update);
}
#endif

#if STAGE == STAGE_SCALED_WRITE
// Invocation: field tile `tile`: copied when the update's bilinear reads over a frame tile
// the slot takes (HaloPasses::fieldRects of it) meet it. Whole field tiles: a superset of the
// CPU path's rectangles, whose extra pixels hold the current field, which no read of the slot
// reaches.
void scaledWrite(int tile) {
    if (tile >= uFieldTilesX * uFieldTilesY) return;
    int fx = tile % uFieldTilesX, fy = tile / uFieldTilesX, T = GENERATION_TILE, q = uScaleQ64;
    ivec2 X = ivec2(fx * T, fx * T + T), Y = ivec2(fy * T, fy * T + T);  // [a, b)
    int x0 = max(0, (max(0, X.x - 3) * q) / (64 * T) - 1), x1 = min(uTilesX - 1, (X.y * q) / (64 * T) + 1);
    int y0 = max(0, (max(0, Y.x - 3) * q) / (64 * T) - 1), y1 = min(uTilesY - 1, (Y.y * q) / (64 * T) + 1);
    for (int ty = y0; ty <= y1; ++ty) {
        int r0 = max(0, (ty * T * 64) / q - 1), r1 = min(uFieldSize.y, (min(uFrameSize.y, ty * T + T) * 64) / q + 2);
        if (r0 >= Y.y || r1 <= Y.x) continue;
        for (int tx = x0; tx <= x1; ++tx) {
            int c0 = max(0, (tx * T * 64) / q - 1), c1 = min(uFieldSize.x, (min(uFrameSize.x, tx * T + T) * 64) / q + 2);
            if (c0 < X.y && c1 > X.x && writes(ty * uTilesX + tx)) {
                appendField(uWriteList, tile);
                return;
            }
        }
    }
}
#endif
