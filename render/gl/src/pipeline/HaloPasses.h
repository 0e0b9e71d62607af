#pragma once
// The halo stages between slab passes (Section 4 of the paper; docs/halo-pipeline.md):
// - merge: fold a chunk's seeds into the cumulative seed image S (max), with an occlusion query
//   that tells whether S grew;
// - generation: H0 = |grad S| and N spreading passes into the halo field H. Limited (the
//   default) to the tiles where the merges since the last generation grew S, grown by the halos'
//   reach: elsewhere every H_i is already that of the current S. Skipped when S did not grow at
//   all. A reduced field (HaloFieldLayout) and RenderOptions::fullGeneration generate the whole
//   field instead, skipped on the GPU (conditional rendering on the merge's query).
// - update: the running max A of the fields (masked by S: halos lie outside their objects) and
//   the emissive composite, after the field has waited out the depth window. A limited
//   generation's field is applied (and copied into the depth window) only over the tiles it
//   redrew: elsewhere it equals the field applied before, and since S only grows and A is a
//   running max, applying that again cannot change A or the colour (docs/halo-pipeline.md).
#include <vector>

#include <glm/glm.hpp>

#include "gl/GLObjects.h"
#include "halo/FramePlan.h"
#include "pipeline/FrameTargets.h"
#include "pipeline/GpuTileLists.h"
#include "pipeline/PassContext.h"
#include "pipeline/TileRuns.h"

namespace halo::pipeline {

/// The defines of a program over `groups` groups of halo channels (HALO_GROUPS, and
/// HALO_LAYERED when the halo images are array textures; shaders/halo_images.glsl).
std::vector<std::string> groupDefines(int groups);

class HaloPasses {
public:
    /// Whether a frame's generations are limited to where the seeds changed (not
    /// RenderOptions::fullGeneration; a reduced field too, on either tile lists); the slab pass
    /// then merges its own seeds.
    static bool limitedGeneration(const FramePlan&, bool fullGeneration, bool /*gpuLists*/) { return !fullGeneration; }
    /// Prepares the frame's programs and queries (a frame with halos only).
    /// With `gpuLists` a limited generation's tile lists are made on the GPU (and the barrier
    /// before each generation makes the slab's marks visible to its compute passes).
    void begin(PassContext& ctx, FrameTargets& targets, const FramePlan& plan, bool fullGeneration,
               GpuTileLists* gpuLists = nullptr);
    /// Folds chunk g's seeds into S over `tiles`, the ones the slab pass drew (null: it drew
    /// none, so S cannot grow; the query still runs, empty).
    void merge(int g, const TileDraw* tiles);
    /// One generation: the field of S, applied now or after the depth window.
    void generation();
    /// After the last chunk: emissive halos get the last generation and the waiting fields.
    void finish();
    int generations() const { return generations_; }
    /// With GPU tile lists: takes the frame's statistics from them (after GpuTileLists::readStats).
    void finishFrame();
    /// Mean fraction of the frame's tiles a limited generation redrew (1 for whole-field ones).
    double generatedFraction() const { return generations_ ? tileSum_ / generations_ : 0.0; }
    /// Generations the queries let pass without work (read after the frame's glFinish).
    int skippedGenerations() const;

    /// Gradient + N spreading passes from the array texture `seed` (bound to its unit) into the
    /// field targets, every group at once; returns the texture holding H. `spread`: d, one vec4
    /// a group. The viewport must be the field's. With `tiles` (passes + 1 of them) pass i
    /// (0: the gradient) draws only the pixels of tiles[i].
    static GLuint generate(PassContext& ctx, FrameTargets& targets, GLuint seed, int passes,
                           const std::vector<glm::vec4>& spread, const std::vector<TileDraw>* tiles = nullptr);

private:
    /// Applies `field`, generated after chunk `chunk` (its depth fade), mixed with the next
    /// generation's field `next` by the plan's lagBlend (0: alone), over `tiles` (null: all).
    /// With GPU tile lists, `list` (>= 0) is the GPU list of the tiles instead.
    void apply(GLuint field, GLuint next, const TileSet* tiles, int chunk, int list = -1);
    /// Applies the field waiting in ring slot `slot`, mixed with `next` (0: alone); limited,
    /// over the slot's tiles and `nextTiles`, those of `next`.
    void applySlot(int slot, GLuint next, const TileMask* nextTiles, int chunk);
    void copyRects(GLuint from, GLuint to, const std::vector<ScreenRect>& rects) const;
    GLuint fullGeneration(bool scaled);
    /// The dirty tiles since the last generation, grown for each pass by how far its image can
    /// change (genDraw_; false when S did not grow), and in tiles_ by the update's reach.
    /// Clears the marks.
    bool buildTiles();
    /// buildTiles for a reduced field: the passes' tiles are the field's, the update's the frame's.
    void buildTilesScaled();
    /// A reduced field's viewport and scissor (the frame's rect in field pixels).
    void fieldViewport() const;
    /// The field pixels the update reads over frame rects `rects` (bilinear): the same rects at
    /// the frame's resolution.
    std::vector<ScreenRect> fieldRects(const std::vector<ScreenRect>& rects) const;
    /// The same on the GPU (GpuTileLists::generationLists, generationListsScaled for a reduced
    /// field), with the depth window's lists of this generation: apply the history's
    /// `applyBits`, write its lowest `writeBits`.
    void buildTilesGpu(glm::ivec2 applyBits, int writeBits);
    /// The depth window's step of a generation (the ring) with GPU tile lists.
    void ringGpu(GLuint field);
    /// The dirty tiles grown by `reach` pixels.
    TileMask grownTiles(int reach) const;
    TileSet tileSet(const TileMask& mask) const;

    PassContext* ctx_ = nullptr;
    GpuTileLists* gpu_ = nullptr;  ///< a limited generation's tile lists on the GPU (null: on the CPU)
    bool gpuBarrier_ = false;      ///< the slab's tile lists on the GPU read its marks after the barrier
    FrameTargets* targets_ = nullptr;
    const FramePlan* plan_ = nullptr;
    GLuint update_ = 0, updateTiles_ = 0, merge_ = 0;
    GLuint updateNew_ = 0, updateComposite_ = 0;  // the two passes of a two-step update (twoStep_)
    bool twoStep_ = false;
    bool updateFilters_ = false;  // the update reads A's neighbours (PROFILE_FILTER): not in place
    std::vector<glm::vec4> spread_;  // d, one vec4 a group
    std::vector<gl::Query> queries_;  // per chunk: did the merge grow S?
    GLuint lastQuery_ = 0;
    int generated_ = 0, generations_ = 0, skipped_ = 0;
    bool limited_ = false;
    double tileSum_ = 0;
    std::vector<TileDraw> genDraw_;  ///< one a generation pass
    TileDraw updateDraw_;
    std::vector<std::uint32_t> dirty_;     ///< the marks read back (FrameTargets::marksX x marksY)
    std::vector<std::uint64_t> markRows_;  ///< the same as rows of bits, (marksX + 63) / 64 words a row
    TileSet tiles_;               ///< where the last limited generation's update draws
    TileMask tilesMask_;          ///< the same tiles as a mask
    std::vector<TileMask> ring_;  ///< the tiles of the fields waiting in the depth window
    std::vector<int> ringChunk_;  ///< and the chunk each was generated after
};

} // namespace halo::pipeline
