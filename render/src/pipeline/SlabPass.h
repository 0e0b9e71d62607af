#pragma once
// The slab pass (Sections 3.1 and 4): for one chunk of M view-aligned slices, sample, classify,
// shade, tint by the occlusive halos so far, composite front to back onto the colour, and seed
// the halos. With `mergeSeeds` the pass folds the chunk's seeds into S itself (max, in place)
// and marks the tiles where S grew; otherwise they go to their own target and HaloPasses merges
// them (whole-field generation, whose occlusion query needs a pass of its own). Merging, the pass
// also composites in place and draws only the tiles where some ray has samples in the chunk
// (FrameTargets::tileFirst/tileLast): elsewhere it would leave colour and S as they are.
// The program is specialised with feature defines to what the frame needs.
#include <string>
#include <vector>

#include "halo/FramePlan.h"
#include "pipeline/FrameTargets.h"
#include "pipeline/PassContext.h"
#include "pipeline/TileRuns.h"

namespace halo {
struct Scene;
}

namespace halo::pipeline {

class SlabPass {
public:
    /// Selects the program for the frame and sets its uniforms.
    void begin(PassContext& ctx, const Scene& scene, const FramePlan& plan, const glm::dvec3& spacing,
               bool mergeSeeds);
    /// Draws chunk g over targets' current colour (flipping the colour index unless in place).
    void draw(int g, FrameTargets& targets);
    /// Mean fraction of the frame's tiles the chunks drew (1 where they draw the whole frame).
    double drawnFraction() const { return draws_ ? drawnSum_ / draws_ : 0.0; }
    /// The feature defines of the frame's program.
    const std::vector<std::string>& features() const { return features_; }

private:
    void setUniforms(GLuint prog, const Scene& scene, const FramePlan& plan, const glm::dvec3& spacing) const;

    PassContext* ctx_ = nullptr;
    const FramePlan* plan_ = nullptr;
    GLuint program_ = 0, tileProgram_ = 0;
    bool mergeSeeds_ = false;
    TileDraw tiles_;
    std::vector<std::uint8_t> mask_;
    double drawnSum_ = 0;
    int draws_ = 0;
    std::vector<std::string> features_;
};

} // namespace halo::pipeline
