#pragma once
// The render quality a user picks by name ("Draft", "Final" in the studio's render settings):
// the settings that trade image error for frame time, as `halo-bench error --recommend` chose
// them (bench/README.md, "Draft and final"). A preset sets these fields of a scene and nothing
// else; a scene stores the fields, not the name, so files do not change.
#include <span>

#include "halo/Scene.h"

namespace halo {

struct QualityPreset {
    const char* name;     ///< "draft", "final"
    const char* label;    ///< as the studio shows it
    const char* tooltip;
    double sampleDistance;    ///< RenderSettings::sampleDistance
    int slicesPerGeneration;  ///< HaloSharedSettings::slicesPerGeneration (M)
    bool halfResolution;      ///< HaloSharedSettings::halfResolution
    Reconstruction reconstruction;  ///< RenderSettings::reconstruction
    int surfaceSubsamples;    ///< RenderSettings::surfaceSubsamples
    int seedSubsteps;         ///< RenderSettings::seedSubsteps
};

/// Draft, then Final.
std::span<const QualityPreset> qualityPresets();
/// The preset named `name` ("draft", "final"); null when there is none.
const QualityPreset* findQualityPreset(const char* name);
/// Sets the preset's fields of the scene; the template's N, the halos and the rest stay.
void applyQuality(Scene& s, const QualityPreset& q);
/// The preset whose fields the scene holds, or null (the user's own mix: "Custom").
const QualityPreset* matchingQuality(const Scene& s);

} // namespace halo
