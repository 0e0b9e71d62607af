#include "halo/WarmPrograms.h"

#include "halo/Scene.h"

#include <algorithm>
#include <cmath>

namespace halo {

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
    std::vector<Scene> all = oneEditAway(scene);
    all.insert(all.begin(), scene);
    int programs = 0;
    for (Scene s : all) {
        s.render.sampleDistance *= 8;
        programs = renderer.render(s, width, height).programs;
    }
    return programs;
}

} // namespace halo
