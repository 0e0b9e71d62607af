#include "halo/FramePlan.h"

#include "halo/Scene.h"
#include "halo/Volume.h"

#include <algorithm>

namespace halo {

FramePlan makeFramePlan(const Scene& scene, const Volume& volume, int width, int height, double autoScale,
                        const FrameWindow& window) {
    FramePlan plan;
    plan.setup = makeFrameSetup(scene, volume, width, height, window);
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
        c.spread = std::clamp(p.spread, 0.0, 1.0);
        c.needsValueTable = !p.linkToTransferFunction &&
                            !(p.valueInfluence.isConstant() && p.valueInfluence.evaluate(0.0) == 1.0);
        c.needsDirectionTable = !p.directionalInfluence.isConstant();
        c.params = p;
        plan.valueTables |= c.needsValueTable;
        plan.directionTables |= c.needsDirectionTable;
        plan.anyFocus |= p.focus.enabled;
    }
    const bool halos = plan.anyHalo();
    plan.M = halos ? std::max(1, scene.haloSettings.slicesPerGeneration) : std::max(1, plan.setup.sliceCount);
    plan.chunks = (plan.setup.sliceCount + plan.M - 1) / plan.M;
    plan.lag = halos ? haloLagGenerations(scene.haloSettings, scene.render.sampleDistance, plan.M) : 0;
    plan.seedSubsteps = halos ? std::clamp(scene.render.seedSubsteps, 1, kMaxSeedSubsteps) : 1;
    // Hidden structures still seed halos, so rays go on through opaque material while one is active.
    plan.termination = halos ? 2.0 : scene.render.earlyTermination;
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
