#pragma once
// The slab pass (Sections 3.1 and 4): for one chunk of M view-aligned slices, sample, classify,
// shade, tint by the occlusive halos so far, composite front to back onto the colour, and seed
// the halos. With `mergeSeeds` the pass folds the chunk's seeds into S itself (max, in place)
// and marks the tiles where S grew; otherwise they go to their own target and HaloPasses merges
// them (whole-field generation, whose occlusion query needs a pass of its own).
// The program is specialised with feature defines to what the frame needs.
#include <string>
#include <vector>

#include "halo/FramePlan.h"
#include "pipeline/FrameTargets.h"
#include "pipeline/PassContext.h"

namespace halo {
struct Scene;
}

namespace halo::pipeline {

class SlabPass {
public:
    /// Selects the program for the frame and sets its uniforms.
    void begin(PassContext& ctx, const Scene& scene, const FramePlan& plan, const glm::dvec3& spacing,
               bool mergeSeeds);
    /// Draws chunk g over targets' current colour, flipping the colour index.
    void draw(int g, FrameTargets& targets);
    /// The feature defines of the frame's program.
    const std::vector<std::string>& features() const { return features_; }

private:
    PassContext* ctx_ = nullptr;
    const FramePlan* plan_ = nullptr;
    GLuint program_ = 0;
    bool mergeSeeds_ = false;
    std::vector<std::string> features_;
};

} // namespace halo::pipeline
