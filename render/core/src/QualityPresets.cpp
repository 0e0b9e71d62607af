#include "halo/QualityPresets.h"

#include <cstring>

namespace halo {

namespace {

// From `halo-bench error --dataset cthead --preset white-contour,dark-depth-halo --size 256
// --recommend` (2026-12-24, llvmpipe, ranked by the frames' CPU time; bench/README.md "Draft and
// final"): the cheapest setting within the bound for both templates together. The floor is the
// scene default's no-halo pair (stripe 0.71/255; RMSE at least 1/255).
//   Final, within 1.25x (stripe <= 1.89/255, RMSE <= 0.0049): M 4, ds 0.25; white-contour
//     stripe 1.53, RMSE 0.0016 (its scene default, M 2 ds 0.5: 2.15, outside); dark-depth-halo
//     0.74, 0.0011. 1.34x and 1.72x the scene default's frame time.
//   Draft, within 4x (stripe <= 3.84/255, RMSE <= 0.0157): M 2, ds 1; white-contour stripe 3.51,
//     RMSE 0.0033; dark-depth-halo 2.41, 0.0024. 0.61x and 0.84x the default's frame time.
// The half-resolution field was far outside both (stripe 26-45/255, and 1.4-3.1x the full
// field's time on llvmpipe) and cubic-slices costs 1.6-2.3x linear for the same error against
// its own converged render, so both stay as a new scene has them: full resolution and Auto
// (linear in the view, cubic for exports of thick slices).
constexpr QualityPreset kPresets[] = {
    {.name = "draft", .label = "Draft",
     .tooltip = "Fast settings for editing: sample distance 1, M 2 (within 4x the default view's "
                "no-halo error against the converged render; 0.6 to 0.85 of the default's frame time)",
     .sampleDistance = 1.0, .slicesPerGeneration = 2, .halfResolution = false,
     .reconstruction = Reconstruction::Auto, .surfaceSubsamples = 4, .seedSubsteps = 1},
    {.name = "final", .label = "Final",
     .tooltip = "Settings for figures: sample distance 0.25, M 4 (within 1.25x the default view's "
                "no-halo error against the converged render; 1.3 to 1.7x the default's frame time)",
     .sampleDistance = 0.25, .slicesPerGeneration = 4, .halfResolution = false,
     .reconstruction = Reconstruction::Auto, .surfaceSubsamples = 4, .seedSubsteps = 1},
};

} // namespace

std::span<const QualityPreset> qualityPresets() { return kPresets; }

const QualityPreset* findQualityPreset(const char* name) {
    for (const QualityPreset& q : kPresets)
        if (std::strcmp(q.name, name) == 0) return &q;
    return nullptr;
}

void applyQuality(Scene& s, const QualityPreset& q) {
    s.render.sampleDistance = q.sampleDistance;
    // M exactly, as the grid measured it: not the cadence paced by depth.
    s.haloSettings.slicesPerGeneration = q.slicesPerGeneration;
    s.haloSettings.generations = 0;
    s.haloSettings.halfResolution = q.halfResolution;
    s.render.reconstruction = q.reconstruction;
    s.render.surfaceSubsamples = q.surfaceSubsamples;
    s.render.seedSubsteps = q.seedSubsteps;
}

const QualityPreset* matchingQuality(const Scene& s) {
    for (const QualityPreset& q : kPresets) {
        Scene t = s;
        applyQuality(t, q);
        if (t.render == s.render && t.haloSettings == s.haloSettings) return &q;
    }
    return nullptr;
}

} // namespace halo
