#pragma once
// The tile lists of a frame with halos built on the GPU, so that the CPU does not wait for the
// GPU between chunks (docs/halo-pipeline.md, "Tile lists on the GPU"). The CPU path reads the
// seed marks (HaloPasses::buildTiles) and the open tiles (SlabPass::updateTermination) back
// after every chunk; here compute passes (shaders/tile_lists.comp) turn them into lists of
// tiles that the tile passes draw with glDrawArraysIndirect (TileDraw::useList) and the copies
// draw (shaders/tile_copy.frag). The same tiles as the CPU path's, so the same image bit for
// bit. The frame's statistics (tiles drawn, stopped, generations skipped) are counted on the
// GPU and read once, after the frame's glFinish (readStats).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "gl/GLObjects.h"
#include "gl/Waits.h"
#include "halo/GlBindings.h"
#include "pipeline/FrameTargets.h"
#include "pipeline/PassContext.h"
#include "pipeline/TileRuns.h"

namespace halo::pipeline {

class GpuTileLists {
public:
    /// The lists: the chunk's slab tiles, a generation's passes, its update, the tiles of the
    /// depth window's fields to apply and to write, and those the last applications read.
    static constexpr int kSlab = 0, kGen = 1, kUpdate = kGen + kMaxTilePasses + 1, kApply = kUpdate + 1,
                         kWrite = kApply + 1, kFinish = kWrite + 1, kFinishLists = 4, kLists = kFinish + kFinishLists;
    /// The most generations a field waits (FramePlan::lag) that the history holds.
    static constexpr int kMaxLag = 255;

    /// Whether the GPU path can draw a frame of `passes` spreading passes and `lag` generations
    /// of depth window at width x height (points kGenerationTile wide over the padded frame).
    static bool supported(int width, int height, int passes, int lag);
    /// Prepares the buffers for `targets`' tile grid and a frame of `chunks` chunks and the
    /// depth window's `lag`; clears the per-frame state and uploads the tiles' slice ranges.
    void begin(PassContext& ctx, FrameTargets& targets, int chunks, int lag);

    /// Tile termination's stages before a chunk (after the barrier that made the last chunk's
    /// open marks visible): tiles drawn last chunk with no open pixel inside `rect` turn opaque.
    void updateOpaque(int reachTiles);
    /// The chunk's list (kSlab): the tiles with samples in [first, last] not stopped
    /// (reachTiles < 0: no tile termination). Counted as chunk `chunk`.
    void slabList(int first, int last, int reachTiles, int chunk);
    /// A limited generation's lists from the seed marks (clearing them): pass i's tiles in
    /// kGen + i, each within grow[i] marks of a mark; kUpdate within updateGrow; the history
    /// shifted; kApply the tiles whose history holds bit applyBits.x or .y (-1: none), kWrite
    /// those whose lowest writeBits bits hold one. Counted as generation `generation`.
    void generationLists(const std::vector<int>& grow, int updateGrow, glm::ivec2 applyBits, int writeBits,
                         int generation);
    /// The same for a reduced field (HaloPasses::buildTilesScaled's tiles): pass i's field
    /// tiles in kGen + i, within reach[i] field pixels of a mark's field pixels; kUpdate the
    /// frame tiles whose bilinear reads meet the last pass's; kApply as above; kWrite the
    /// field tiles the update's reads over the frame tiles of the written slot meet.
    void generationListsScaled(const std::vector<int>& reach, glm::ivec2 applyBits, int writeBits, int generation);
    /// List `list` (one of kFinish...): the tiles whose history holds bit bits.x or .y.
    void historyList(int list, glm::ivec2 bits);
    /// Copies the tiles of `list` from halo image `from` into framebuffer `toFbo` (the other
    /// image's layers; shaders/tile_copy.frag). Binds `from` to kUnitField and `toFbo`.
    /// `field`: the list holds field tiles (a reduced field's kWrite).
    void copyTiles(GLuint from, GLuint toFbo, int list, bool field = false);

    /// Draws `list` as points with the bound program (the caller has set the viewport).
    void drawPoints(int list) const;
    int paddedWidth() const { return tilesX_ * kGenerationTile; }
    int paddedHeight() const { return tilesY_ * kGenerationTile; }
    /// The halo field's tiles (the frame's for a field at the frame's resolution), and the
    /// field in whole tiles: a reduced field's pass lists are drawn over it.
    int fieldTiles() const { return fieldTilesX_ * fieldTilesY_; }
    int fieldPaddedWidth() const { return fieldTilesX_ * kGenerationTile; }
    int fieldPaddedHeight() const { return fieldTilesY_ * kGenerationTile; }

    /// After the frame's glFinish: reads the statistics (one wait).
    void readStats(gl::Waits& waits);
    /// Tiles the slab pass drew in chunk g, and a generation's last pass (readStats).
    std::uint32_t chunkTiles(int g) const { return at(std::size_t(tiles_) + std::size_t(g)); }
    std::uint32_t generationTiles(int k) const { return at(std::size_t(tiles_) + std::size_t(chunks_) + std::size_t(k)); }
    /// Whether tile i was stopped at the last chunk (readStats).
    bool stopped(int i) const { return at(std::size_t(i)) != 0; }
    int tiles() const { return tiles_; }

private:
    std::uint32_t at(std::size_t i) const { return i < stats_.size() ? stats_[i] : 0; }
    GLuint stage(const char* name);
    void dispatch(GLuint prog, int invocations);
    void resetCount(int list);
    void bindBuffers() const;
    void commonUniforms(GLuint prog) const;

    PassContext* ctx_ = nullptr;
    FrameTargets* targets_ = nullptr;
    int tilesX_ = 0, tilesY_ = 0, tiles_ = 0, chunks_ = 0, histWords_ = 1;
    int fieldTilesX_ = 0, fieldTilesY_ = 0;
    std::size_t stateWords_ = 0, statsWords_ = 0;
    gl::Buffer commands_, points_, state_, statsBuf_;
    gl::VertexArray vao_;
    TileDraw copyDraw_;
    std::vector<std::uint32_t> stats_;
    std::vector<std::int32_t> ranges_;
};

} // namespace halo::pipeline
