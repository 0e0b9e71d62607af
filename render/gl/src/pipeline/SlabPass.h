#pragma once
// The slab pass (Sections 3.1 and 4): for one chunk of M view-aligned slices, sample, classify,
// shade, tint by the occlusive halos so far, composite front to back onto the colour, and seed
// the halos. With `mergeSeeds` the pass folds the chunk's seeds into S itself (max, in place)
// and marks the tiles where S grew; otherwise they go to their own target and HaloPasses merges
// them (whole-field generation, whose occlusion query needs a pass of its own). With halos the
// pass composites in place and draws only the tiles where some ray has samples in the chunk
// (FrameTargets::tileFirst/tileLast): elsewhere it would leave colour and S as they are.
// Tile termination (the early ray termination of a frame with halos): a tile whose pixels are
// all at least FramePlan::tileTermination opaque, with every tile within the halos' reach as
// opaque, is drawn no more. What its later samples would add, and what the seeds they would
// leave add through the field to the tiles around it (all opaque), is composited behind that
// opacity, so no pixel of the image changes by more than 1 - tileTermination
// (docs/halo-pipeline.md, "Tile termination"). The seeds, the field and A do change there.
// The program is specialised with feature defines to what the frame needs.
#include <string>
#include <vector>

#include "halo/FramePlan.h"
#include "pipeline/FrameTargets.h"
#include "pipeline/GpuTileLists.h"
#include "pipeline/PassContext.h"
#include "pipeline/TileRuns.h"

namespace halo {
struct Scene;
}

namespace halo::pipeline {

class VolumeTextures;

class SlabPass {
public:
    /// Selects the program for the frame (reading `volume`'s bricks when it is partitioned) and
    /// sets its uniforms. colorTermination: stop shading and compositing at
    /// FramePlan::colorTermination (RenderOptions::colorTermination).
    void begin(PassContext& ctx, const Scene& scene, const FramePlan& plan, const VolumeTextures& volume,
               bool mergeSeeds, bool tileTermination = true, GpuTileLists* gpuLists = nullptr,
               bool colorTermination = true);
    /// Draws chunk g over targets' current colour (flipping the colour index unless in place).
    void draw(int g, FrameTargets& targets);
    /// With GPU tile lists: takes the frame's statistics from them (after GpuTileLists::readStats).
    void finishFrame(int chunks, const FrameTargets& targets);
    /// Mean fraction of the frame's tiles the chunks drew (1 where they draw the whole frame).
    double drawnFraction() const { return draws_ ? drawnSum_ / draws_ : 0.0; }
    /// Fraction of the tiles with samples that tile termination has stopped so far.
    double terminatedFraction() const { return terminatedFraction_; }
    /// Draws of the seeds-only program so far (opaque tiles, besides a chunk's own draw).
    int seedOnlyDraws() const { return seedOnlyDraws_; }
    /// With halos: the tiles the last draw drew (null: none), for the merge pass that follows.
    const TileDraw* lastTiles() const { return drewTiles_ ? &tiles_ : nullptr; }
    /// The feature defines of the frame's program.
    const std::vector<std::string>& features() const { return features_; }

private:
    /// Reads which tiles the last chunk left below the termination opacity and updates the
    /// opaque and the stopped tiles.
    void updateTermination(FrameTargets& t);

    /// The CPU path's tile lists of chunk [first, last] (false: no tile to draw): into tiles_,
    /// and, where opaque tiles are drawn apart (splitOpaque_), those into seedTiles_.
    bool cpuTiles(int g, int first, int last, FrameTargets& t);
    /// The frame's uniforms on `prog`, one of its slab programs.
    void setUniforms(GLuint prog) const;

    PassContext* ctx_ = nullptr;
    GpuTileLists* gpu_ = nullptr;  // the tile lists made on the GPU (null: on the CPU)
    const FramePlan* plan_ = nullptr;
    GLuint program_ = 0;  // over the whole frame without halos, over tiles with them
    bool mergeSeeds_ = false;
    bool tiled_ = false;      // a frame with halos: tile passes, in place
    bool prevPoint_ = false;  // the crossings' previous point kept in FrameTargets::prevPoint
    bool drewTiles_ = false;
    TileDraw tiles_;
    std::vector<std::uint8_t> mask_, lastMask_;  // the tiles this chunk and the last one drew
    const Scene* scene_ = nullptr;
    const VolumeTextures* volume_ = nullptr;
    // On the CPU path with tile termination and colour termination: the tiles found opaque
    // (opaque_, every pixel colour-terminated) drawn with the seeds-only program (SEEDS_ONLY),
    // made at the first such tile of a frame; llvmpipe runs both sides of the colour's branch.
    bool splitOpaque_ = false;
    bool colorTermination_ = true;  // RenderOptions::colorTermination
    GLuint seedProgram_ = 0;
    std::vector<std::string> seedFeatures_;
    std::vector<std::uint8_t> seedMask_;
    TileDraw seedTiles_;
    bool drawMain_ = false, drawSeeds_ = false;  // the chunk's lists are not empty
    int seedOnlyDraws_ = 0;
    double drawnSum_ = 0;
    int draws_ = 0;
    bool termination_ = false;
    int terminationReach_ = 0;  // tiles
    std::vector<std::uint32_t> open_;
    std::vector<std::uint8_t> opaque_, stopped_;
    double terminatedFraction_ = 0;
    std::vector<std::string> features_;
};

} // namespace halo::pipeline
