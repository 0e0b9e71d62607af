#pragma once
// Stage 1 of a frame: the scene's functions baked into lookup tables (the transfer function, and
// per halo channel h_v, h_d and the profile), kept on the CPU too for empty-space skipping.
#include <vector>

#include "gl/GLObjects.h"
#include "halo/FramePlan.h"
#include "halo/GlBindings.h"

namespace halo {
struct Scene;
}

namespace halo::pipeline {

class LookupTables {
public:
    LookupTables();
    /// Bakes and uploads the tables the frame needs (halo tables only when a halo is active, the
    /// label tables only when the plan uses labels).
    void bake(const Scene& scene, const FramePlan& plan);
    /// Binds the tables the plan's programs read to their units (GlBindings.h).
    void bind(const FramePlan& plan) const;

    /// RGBA entries, 4 floats each: the transfer function (kTfSize) and the value influences,
    /// one layer of kHvSize entries a group of four channels (valueInfluenceIndex).
    const std::vector<float>& transferFunction() const { return tf_; }
    const std::vector<float>& valueInfluence() const { return hv_; }
    /// Where entry i of channel j's value influence lies in valueInfluence().
    static std::size_t valueInfluenceIndex(int i, int j) {
        return (std::size_t(j / kHaloGroupSize) * kHvSize + std::size_t(i)) * 4 + std::size_t(j % kHaloGroupSize);
    }

private:
    gl::Texture tfTex_, hvTex_, hdTex_, hvLayers_, hdLayers_, profileTex_, labelTex_;
    int labelCount_ = 0;
    std::vector<float> tf_, hv_, hd_, profile_;
};

} // namespace halo::pipeline
