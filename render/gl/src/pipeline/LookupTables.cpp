#include "pipeline/LookupTables.h"

#include "halo/GlBindings.h"
#include "halo/Scene.h"

#include <numbers>

namespace halo::pipeline {

LookupTables::LookupTables() {
    tfTex_ = gl::createLut1D(kTfSize, false);
    // One layer a group of four channels, and for frames of one group plain 1D tables
    // (shaders/halo_images.glsl).
    hvTex_ = gl::createLut1D(kHvSize, false);
    hdTex_ = gl::createLut1D(kHdSize, true);
    hvLayers_ = gl::createLut1DArray(kHvSize, kMaxHaloGroups, false);
    hdLayers_ = gl::createLut1DArray(kHdSize, kMaxHaloGroups, true);
    // Rows 0..kMaxHalos-1: the profiles; the next kMaxHalos rows: their premultiplied integrals
    // (the profile filter).
    profileTex_ = gl::createTexture2D(kProfileSize, 2 * kMaxHalos, GL_RGBA32F, true);
}

void LookupTables::bake(const Scene& scene, const FramePlan& plan) {
    tf_ = scene.transferFunction.bake(kTfSize);
    glTextureSubImage1D(tfTex_.id(), 0, 0, kTfSize, GL_RGBA, GL_FLOAT, tf_.data());
    hv_.assign(std::size_t(kHvSize) * kMaxHalos, 1.0f);
    hd_.assign(std::size_t(kHdSize) * kMaxHalos, 1.0f);
    profile_.assign(std::size_t(kProfileSize) * 2 * kMaxHalos * 4, 0.0f);
    for (int j = 0; j < kMaxHalos; ++j) {
        const HaloChannel& c = plan.halos[j];
        if (!c.active) continue;
        const HaloParams& p = c.params;
        for (int i = 0; i < kHvSize; ++i) hv_[valueInfluenceIndex(i, j)] = float(p.valueInfluence.evaluate(double(i) / (kHvSize - 1)));
        const std::size_t hdLayer = std::size_t(j / kHaloGroupSize) * kHdSize * 4 + std::size_t(j % kHaloGroupSize);
        for (int i = 0; i < kHdSize; ++i)
            hd_[hdLayer + std::size_t(i) * 4] = float(p.directionalInfluence.evaluate((i + 0.5) / kHdSize * 2.0 * std::numbers::pi));
        for (int i = 0; i < kProfileSize; ++i) {
            const glm::dvec4 col = p.profile.evaluate(double(i) / (kProfileSize - 1));
            for (int k = 0; k < 4; ++k) profile_[(std::size_t(j) * kProfileSize + i) * 4 + k] = float(col[k]);
        }
        const std::vector<glm::dvec4> integral = p.profile.premultipliedIntegral(kProfileSize);
        for (int i = 0; i < kProfileSize; ++i)
            for (int k = 0; k < 4; ++k)
                profile_[(std::size_t(kMaxHalos + j) * kProfileSize + i) * 4 + k] = float(integral[std::size_t(i)][k]);
    }
    if (plan.usesLabels()) {
        if (labelCount_ != plan.labelCount) {
            labelTex_ = gl::createTexture2D(plan.labelCount, kLabelRows, GL_RGBA32F, false);
            labelCount_ = plan.labelCount;
        }
        const std::vector<glm::vec4> rows(plan.labelTable.begin(), plan.labelTable.end());
        glTextureSubImage2D(labelTex_.id(), 0, 0, 0, plan.labelCount, kLabelRows, GL_RGBA, GL_FLOAT, rows.data());
    }
    if (!plan.anyHalo()) return;
    if (plan.groups > 1) {
        glTextureSubImage2D(hvLayers_.id(), 0, 0, 0, kHvSize, kMaxHaloGroups, GL_RGBA, GL_FLOAT, hv_.data());
        glTextureSubImage2D(hdLayers_.id(), 0, 0, 0, kHdSize, kMaxHaloGroups, GL_RGBA, GL_FLOAT, hd_.data());
    } else {  // the first layer
        glTextureSubImage1D(hvTex_.id(), 0, 0, kHvSize, GL_RGBA, GL_FLOAT, hv_.data());
        glTextureSubImage1D(hdTex_.id(), 0, 0, kHdSize, GL_RGBA, GL_FLOAT, hd_.data());
    }
    glTextureSubImage2D(profileTex_.id(), 0, 0, 0, kProfileSize, 2 * kMaxHalos, GL_RGBA, GL_FLOAT, profile_.data());
}

void LookupTables::bind(const FramePlan& plan) const {
    glBindTextureUnit(kUnitTf, tfTex_.id());
    glBindTextureUnit(kUnitProfile, profileTex_.id());
    glBindTextureUnit(kUnitHv, plan.groups > 1 ? hvLayers_.id() : hvTex_.id());
    glBindTextureUnit(kUnitHd, plan.groups > 1 ? hdLayers_.id() : hdTex_.id());
    if (labelTex_) glBindTextureUnit(kUnitLabelTable, labelTex_.id());
}

} // namespace halo::pipeline
