#include "halo/WarmPrograms.h"

#include "halo/FrameSetup.h"
#include "halo/Scene.h"

#include <algorithm>
#include <cmath>

namespace halo {

namespace {
constexpr int kWarmSize = 64;  // pixels a side of the frames that compile
} // namespace

std::vector<Scene> oneEditAway(const Scene& scene) {
    std::vector<Scene> out;
    for (std::size_t j = 0; j < scene.halos.size() && j < std::size_t(kMaxHalos); ++j) {
        const HaloParams& h = scene.halos[j];
        if (!h.draws()) continue;
        Scene t = scene;
        t.halos[j].type = h.type == HaloType::Emissive ? HaloType::Occlusive : HaloType::Emissive;
        out.push_back(t);
        if (h.alpha != 1.0) continue;  // the power is never taken by squaring (wholeBeta)
        Scene b = scene;
        const bool whole = h.beta >= 1.0 && h.beta <= 64.0 && h.beta == std::floor(h.beta);
        b.halos[j].beta = whole ? h.beta + 0.5 : std::clamp(std::round(h.beta), 1.0, 64.0);
        out.push_back(b);
    }
    return out;
}

int warmPrograms(Renderer& renderer, const Scene& scene, int width, int height) {
    // The defines depend on the frame's size only through whether the halo field is scaled
    // (FIELD_SCALED): a small frame whose field is scaled as the asked one's is compiles the same
    // programs at a fraction of its cost (a 1000 x 800 frame of the CT head takes seconds). The
    // sample distance stays: with M it sets the depth window's lag, and its blend is a define
    // (LAG_BLEND in the update).
    const bool scaled = haloFieldLayout(scene.haloSettings, width, height).scaleQ64 != 64;
    std::vector<Scene> all = oneEditAway(scene);
    all.insert(all.begin(), scene);
    int programs = 0;
    for (Scene s : all) {
        s.haloSettings.referenceSize = scaled ? kWarmSize / 2 : 0;
        programs = renderer.render(s, kWarmSize, kWarmSize).programs;
    }
    return programs;
}

} // namespace halo
