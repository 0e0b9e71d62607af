#include "halo/FramePlan.h"

#include "halo/LabelMap.h"
#include "halo/Scene.h"
#include "halo/Smoothing.h"
#include "halo/Volume.h"

#include <algorithm>
#include <cmath>

namespace halo {

namespace {

// The label tables (FramePlan.h, LabelRow) of the scene's halos and label styles.
void planLabels(FramePlan& plan, const Scene& scene, const LabelMap& map) {
    const int n = int(map.entries.size());
    plan.labelCount = n;
    plan.labelTable.assign(std::size_t(kLabelRows) * n, glm::dvec4(0));
    auto at = [&](int row, int i) -> glm::dvec4& { return plan.labelTable[std::size_t(row) * n + i]; };
    for (int i = 0; i < n; ++i) {
        for (int g = 0; g < kMaxHaloGroups; ++g) at(kLabelRowHalo + g, i) = glm::dvec4(1);
        at(kLabelRowShow, i) = glm::dvec4(1, 0, 0, 0);
    }
    for (int j = 0; j < kMaxHalos; ++j) {
        HaloChannel& c = plan.halos[j];
        if (!c.active || !c.params.labelInfluence.enabled) continue;
        const int row = kLabelRowHalo + j / kHaloGroupSize, k = j % kHaloGroupSize;
        for (int i = 0; i < n; ++i) at(row, i)[k] = 0;
        bool any = false;
        for (const LabelWeight& w : c.params.labelInfluence.labels) {
            const int i = resolveLabel(map, w.name, w.value);
            if (i < 0) continue;
            at(row, i)[k] = std::clamp(w.weight, 0.0, 1.0);
            any = any || w.weight > 0;
        }
        if (any) plan.labelMask |= 1 << j;
        else c.active = false;  // seeds nowhere
    }
    const double tint = std::clamp(scene.labels.tint, 0.0, 1.0);
    if (tint > 0)
        for (int i = 1; i < n; ++i) at(kLabelRowColor, i) = glm::dvec4(map.entries[std::size_t(i)].color * tint, tint);
    bool display = tint > 0;
    auto apply = [&](const LabelStyle& st, int i) {
        if (st.shown() != 1.0 || (st.visible && st.solid > 0)) {
            at(kLabelRowShow, i).r = std::clamp(st.shown(), 0.0, 1.0);
            at(kLabelRowShow, i).g = st.visible ? std::clamp(st.solid, 0.0, 1.0) : 0.0;
            display = true;
        }
        if (st.recolor) {
            at(kLabelRowColor, i) = glm::dvec4(glm::clamp(st.color, 0.0, 1.0), 1.0);
            display = true;
        }
    };
    // A style named "*" applies to every label but the background; named ones override it.
    for (const LabelStyle& st : scene.labels.styles)
        if (st.name == kAllLabels)
            for (int i = 1; i < n; ++i) apply(st, i);
    for (const LabelStyle& st : scene.labels.styles) {
        const int i = st.name == kAllLabels ? -1 : resolveLabel(map, st.name, st.value);
        if (i >= 0) apply(st, i);
    }
    plan.labelDisplay = display;
    for (int i = 0; i < n && !plan.labelSolid; ++i) plan.labelSolid = at(kLabelRowShow, i).g > 0;
    if (!plan.usesLabels()) {
        plan.labelCount = 0;
        plan.labelTable.clear();
    }
}

// Drops the channels planLabels made inactive from the masks.
void recountMasks(FramePlan& plan) {
    plan.occlusiveMask = plan.emissiveMask = 0;
    plan.valueTables = plan.directionTables = plan.anyFocus = plan.anyDepthFade = false;
    plan.groups = 1;
    int last = 0;
    for (int j = 0; j < kMaxHalos; ++j) {
        const HaloChannel& c = plan.halos[j];
        if (!c.active) continue;
        plan.groups = j / kHaloGroupSize + 1;
        last = j;
        (c.emissive ? plan.emissiveMask : plan.occlusiveMask) |= 1 << j;
        plan.valueTables |= c.needsValueTable;
        plan.directionTables |= c.needsDirectionTable;
        plan.anyFocus |= c.params.focus.enabled;
        plan.anyDepthFade |= c.params.depthFade.enabled;
    }
    // RGB32F is not a colour-renderable format GL guarantees: three channels take RGBA.
    plan.components = plan.groups > 1 || last >= 2 ? 4 : last + 1;
}

} // namespace

std::vector<float> solidLabelField(const LabelMap& m, const FramePlan& plan) {
    const glm::ivec3 d = m.dims;
    const std::size_t n = m.voxels.size();
    std::vector<float> a(n);
    const std::size_t count = std::size_t(plan.labelCount);
    for (std::size_t i = 0; i < n; ++i)
        a[i] = m.voxels[i] < count ? float(plan.labelTable[kLabelRowShow * count + m.voxels[i]].g) : 0.0f;
    gaussianSmooth(a, d, glm::dvec3(1.0));
    return a;
}

bool profileNeedsFilter(const ColorRamp& profile) {
    // The filter reads the profile as 0 below 0: one linear piece that starts transparent is
    // continuous there and bends only at 1, where the intensity is clamped.
    return !profile.isOnePiece() || profile.evaluate(0.0).a > 0.0;
}

int slicesPerGeneration(const HaloSharedSettings& s, int sliceCount) {
    if (s.generations <= 0) return param::kSlicesPerGeneration.clamp(s.slicesPerGeneration);
    // At most G generations over the depth, and never more often than every M slices: a small
    // volume or coarse slices keep the scene's M (more generations would cost without a change
    // to see, the look being invariant in M), a deep one or fine slices keep G.
    const int g = param::kGenerations.clamp(s.generations);
    const int m = param::kSlicesPerGeneration.clamp(s.slicesPerGeneration);
    return param::kSlicesPerGeneration.clamp(std::max(m, (std::max(1, sliceCount) + g - 1) / g));
}

FramePlan makeFramePlan(const Scene& scene, const Volume& volume, int width, int height, double autoScale,
                        const FrameWindow& window, const LabelMap* labels) {
    FramePlan plan;
    plan.setup = makeFrameSetup(scene, volume, width, height, window);
    plan.volumeColors = volume.hasColor() && scene.render.volumeColors;
    for (int j = 0; j < kMaxHalos && j < int(scene.halos.size()); ++j) {
        const HaloParams& p = scene.halos[j];
        if (!p.draws()) continue;
        HaloChannel& c = plan.halos[j];
        c.active = true;
        c.emissive = p.type == HaloType::Emissive;
        (c.emissive ? plan.emissiveMask : plan.occlusiveMask) |= 1 << j;
        c.linked = p.linkToTransferFunction;
        c.alpha = p.alpha;
        c.beta = p.beta;
        if (p.gradientScale > 0) {
            c.gradientScale = p.gradientScale;
        } else {
            if (autoScale < 0) autoScale = autoGradientScale(volume);
            c.gradientScale = autoScale;
        }
        c.hdMean = p.directionalInfluence.mean();
        c.opacityScale = p.opacityScale;
        c.spread = param::kSpread.clamp(p.spread);  // the range a file may hold (Parameters.h)
        c.needsValueTable = !p.linkToTransferFunction &&
                            !(p.valueInfluence.isConstant() && p.valueInfluence.evaluate(0.0) == 1.0);
        c.needsDirectionTable = !p.directionalInfluence.isConstant();
        c.params = p;
        plan.valueTables |= c.needsValueTable;
        plan.directionTables |= c.needsDirectionTable;
        plan.anyFocus |= p.focus.enabled;
    }
    if (labels && scene.labels.any() && labels->dims == volume.dims()) {
        planLabels(plan, scene, *labels);
    } else {
        for (HaloChannel& c : plan.halos)
            if (c.active && c.params.labelInfluence.enabled) c = HaloChannel{};  // seeds nowhere
    }
    recountMasks(plan);
    const bool halos = plan.anyHalo();
    plan.M = halos ? slicesPerGeneration(scene.haloSettings, plan.setup.sliceCount) : std::max(1, plan.setup.sliceCount);
    plan.chunks = (plan.setup.sliceCount + plan.M - 1) / plan.M;
    const HaloLag lag = halos ? haloLag(scene.haloSettings, scene.render.sampleDistance, plan.M) : HaloLag{};
    plan.lag = lag.generations;
    plan.lagBlend = lag.blend;
    plan.seedSubsteps = halos ? param::kSeedSubsteps.clamp(scene.render.seedSubsteps) : 1;
    plan.surfaceSubsamples = param::kSurfaceSubsamples.clamp(scene.render.surfaceSubsamples);
    plan.seedCrossings = halos && scene.render.seedCrossings;
    for (int j = 0; j < kMaxHalos && halos && scene.render.profileFilter; ++j)
        if (plan.halos[j].active && profileNeedsFilter(plan.halos[j].params.profile)) plan.filterMask |= 1 << j;
    // Gradients only where a sample is shaded or seeds; smoothed ones need the texture.
    if (scene.render.shading || halos) plan.gradientSigma = gradientSmoothingSigma(scene.render, volume);
    if (cubicSlices(scene.render) && volume.dims()[cubicSliceAxis(volume)] >= 2) plan.cubicAxis = cubicSliceAxis(volume);
    plan.smooth = smoothReconstruction(scene.render);
    plan.gradientTexture = (scene.render.shading || halos) && (scene.render.precomputedGradients || plan.smoothedGradients());
    // Hidden structures still seed halos, so rays go on through opaque material while one is
    // active (the slab pass stops whole tiles instead: SlabPass, tileTermination).
    plan.termination = halos ? 2.0 : scene.render.earlyTermination;
    plan.tileTermination = halos ? scene.render.earlyTermination : 2.0;
    plan.colorTermination = scene.render.earlyTermination;  // the seeds go on behind it
    plan.tfMaxAlpha = scene.transferFunction.maxAlpha();
    plan.field = haloFieldLayout(scene.haloSettings, width, height, window);
    if (halos && !scene.clipping.cutFaceHalos) {
        const FrameSetup& fs = plan.setup;
        const double centreDepth = fs.dmin + 0.5 * fs.sliceCount * fs.step;
        const double mmPerPixel = fs.perspective ? 2.0 * centreDepth * fs.tanHalfFovY / fs.fullHeight
                                                 : 2.0 * fs.orthoHalfHeight / fs.fullHeight;
        plan.cutFade = (double(1 << plan.field.passes) * plan.field.scale() + 1.0) * mmPerPixel;
    }
    return plan;
}

} // namespace halo
