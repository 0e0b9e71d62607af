#include "pipeline/SlabVariant.h"

#include "halo/PipelineConstants.h"
#include "halo/Scene.h"
#include "pipeline/HaloPasses.h"

#include <algorithm>
#include <cmath>

namespace halo::pipeline {

int wholeBeta(const HaloChannel& c) {
    if (!c.active || c.alpha != 1.0 || !(c.beta >= 1.0 && c.beta <= 64.0) || c.beta != std::floor(c.beta)) return 0;
    return int(c.beta);
}

std::vector<std::string> SlabVariant::defines() const {
    const int channels = 4 * groups;
    const int all = channels >= 32 ? -1 : (1 << channels) - 1;
    auto mask = [&](int m) { return halos ? m & all : 0; };
    auto num = [](const char* name, int v) { return std::string(name) + " " + std::to_string(v); };
    std::vector<std::string> defs;
    if (perspective) defs.push_back("PERSPECTIVE");
    if (gradientTexture) defs.push_back("GRADIENT_TEXTURE");
    if (cubicAxis >= 0) defs.push_back(num("CUBIC_AXIS", cubicAxis));
    if (smooth) defs.push_back("SMOOTH_RECONSTRUCTION");
    if (shading) defs.push_back("SHADING");
    if (halos) defs.push_back("HALOS");
    if (halos && mergeSeeds) defs.push_back("MERGE_SEEDS");
    if (halos && valueTables) defs.push_back("HV_TEXTURE");
    if (halos && directionTables) defs.push_back("HD_TEXTURE");
    if (mask(focusMask)) defs.push_back("FOCUS");
    if (mask(filterMask & occlusiveMask)) defs.push_back("PROFILE_FILTER");
    defs.push_back(num("FILTER_MASK", mask(filterMask)));
    if (labelDisplay) defs.push_back("LABEL_DISPLAY");
    if (labelSolid) defs.push_back("LABEL_SOLID");
    if (volumeColors) defs.push_back("VOLUME_COLORS");
    if (mask(labelMask)) defs.push_back(num("LABEL_MASK", mask(labelMask)));
    if (halos && cutFade) {
        defs.push_back("CUT_FADE");
        defs.push_back(num("CUT_PLANES", std::clamp(cutPlanes, 0, kMaxClipPlanes)));
    }
    defs.push_back(num("SEED_SUBSTEPS", halos ? std::clamp(seedSubsteps, 1, kMaxSeedSubsteps) : 1));
    if (halos && seedCrossings) defs.push_back("SEED_CROSSINGS");
    if (halos && seedCrossings && prevPoint) defs.push_back("PREV_POINT");
    if (surfaceSubsamples > 1) defs.push_back(num("SURFACE_SUBSAMPLES", std::min(surfaceSubsamples, kMaxSurfaceSubsamples)));
    for (const std::string& d : groupDefines(groups)) defs.push_back(d);
    defs.push_back(num("OCC_MASK", mask(occlusiveMask)));
    defs.push_back(num("EMI_MASK", mask(emissiveMask)));
    defs.push_back(num("LINKED_MASK", mask(linkedMask)));
    defs.push_back(num("FOCUS_MASK", mask(focusMask)));
    defs.push_back(num("WHOLE_BETA_MASK", mask(wholeBetaMask)));
    if (halos && tileTermination) defs.push_back("TILE_TERMINATION");
    if (halos && seedsOnly) defs.push_back("SEEDS_ONLY");
    defs.insert(defs.end(), bricks.begin(), bricks.end());
    return defs;
}

SlabVariant slabVariant(const Scene& scene, const FramePlan& plan, bool mergeSeeds, bool tileTermination,
                        bool prevPointUnit) {
    SlabVariant v;
    v.perspective = plan.setup.perspective;
    v.gradientTexture = plan.gradientTexture;
    v.cubicAxis = plan.cubicAxis;
    v.smooth = plan.smooth;
    v.shading = scene.render.shading;
    v.groups = plan.groups;
    v.halos = plan.anyHalo();
    v.mergeSeeds = mergeSeeds;
    v.tileTermination = tileTermination;
    v.valueTables = plan.valueTables;
    v.directionTables = plan.directionTables;
    v.occlusiveMask = plan.occlusiveMask;
    v.emissiveMask = plan.emissiveMask;
    v.filterMask = plan.filterMask;
    for (int j = 0; j < kMaxHalos; ++j) {
        const HaloChannel& c = plan.halos[std::size_t(j)];
        if (!c.active) continue;
        if (c.linked) v.linkedMask |= 1 << j;
        if (c.params.focus.enabled) v.focusMask |= 1 << j;
        if (wholeBeta(c) > 0) v.wholeBetaMask |= 1 << j;
    }
    v.labelDisplay = plan.labelDisplay;
    v.labelSolid = plan.labelSolid;
    v.labelMask = plan.labelMask;
    v.volumeColors = plan.volumeColors;
    v.cutFade = plan.cutFade > 0;
    v.cutPlanes = std::min(kMaxClipPlanes, int(plan.setup.planesEye.size()));
    v.seedSubsteps = plan.seedSubsteps;
    v.seedCrossings = plan.seedCrossings;
    v.prevPoint = prevPointUnit;
    v.surfaceSubsamples = plan.surfaceSubsamples;
    return v;
}

std::vector<SlabFeatureSwitch> slabFeatureSwitches(int groups) {
    const int all = (1 << (4 * groups)) - 1;
    return {
        {"perspective", [](SlabVariant& v) { v.perspective = true; }},
        {"gradient texture", [](SlabVariant& v) { v.gradientTexture = true; }},
        {"cubic axis", [](SlabVariant& v) { v.cubicAxis = 2; }},
        {"smooth reconstruction", [](SlabVariant& v) { v.smooth = true; }},
        {"shading", [](SlabVariant& v) { v.shading = true; }},
        {"merge seeds", [](SlabVariant& v) { v.mergeSeeds = true; }},
        {"tile termination", [](SlabVariant& v) { v.tileTermination = true; }},
        {"seeds only", [](SlabVariant& v) { v.seedsOnly = true; }},
        {"value tables", [](SlabVariant& v) { v.valueTables = true; }},
        {"direction tables", [](SlabVariant& v) { v.directionTables = true; }},
        {"occlusive", [=](SlabVariant& v) { v.occlusiveMask = all; }},
        {"profile filter", [=](SlabVariant& v) { v.occlusiveMask = v.filterMask = all; }},
        {"linked", [=](SlabVariant& v) { v.linkedMask = all; }},
        {"focus", [=](SlabVariant& v) { v.focusMask = all; }},
        {"label display", [](SlabVariant& v) { v.labelDisplay = true; }},
        {"label solid", [](SlabVariant& v) { v.labelDisplay = v.labelSolid = true; }},
        {"label mask", [=](SlabVariant& v) { v.labelMask = all; }},
        {"volume colors", [](SlabVariant& v) { v.volumeColors = true; }},
        {"cut fade", [](SlabVariant& v) { v.cutFade = true; }},
        {"cut planes", [](SlabVariant& v) { v.cutFade = true, v.cutPlanes = kMaxClipPlanes; }},
        {"seed substeps", [](SlabVariant& v) { v.seedSubsteps = kMaxSeedSubsteps; }},
        {"seed crossings", [](SlabVariant& v) { v.seedCrossings = true; }},
        {"crossing substeps", [](SlabVariant& v) { v.seedCrossings = true, v.seedSubsteps = 3; }},
        {"previous point", [](SlabVariant& v) { v.seedCrossings = v.prevPoint = true; }},
        {"surface subsamples", [](SlabVariant& v) { v.surfaceSubsamples = kMaxSurfaceSubsamples; }},
        {"whole beta", [=](SlabVariant& v) { v.wholeBetaMask = all; }},
        // Three bricks along z, every brick texture kind on the units VolumeTextures::brickUnits
        // would give them with gradients, colours, labels and solid labels all on.
        {"volume bricks", [](SlabVariant& v) {
             auto unit = [](int i) { return std::to_string(kUnitFirstBrick + 2 * i); };
             v.bricks = {"VOLUME_BRICKS 3", "BRICK_AXIS 2", "UNIT_VOLUME_BRICKS " + unit(0), "UNIT_GRADIENT_BRICKS " + unit(1),
                         "UNIT_COLOR_BRICKS " + unit(2), "UNIT_LABEL_BRICKS " + unit(3), "UNIT_SOLID_BRICKS " + unit(4)};
         }},
    };
}

} // namespace halo::pipeline
