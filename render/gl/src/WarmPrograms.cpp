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

int warmPrograms(Renderer& renderer, const Scene& scene, int width, int height, const std::function<bool()>& stop,
                 std::vector<std::vector<std::string>>* features) {
    // The frame's size reaches a define only through whether the halo field is scaled
    // (FIELD_SCALED) or its spreading steps fractional (SPREAD_FRACTIONAL), and llvmpipe's compiled code also through whether each texture's sides are
    // powers of two: a frame k times smaller (k the largest power of two dividing both sides,
    // at least 16 pixels left), its halo widths set at a size k times smaller, keeps both and
    // costs a fraction (a 1000 x 800 frame of the CT head takes seconds). The sample distance
    // stays: with M it sets the depth window's lag, whose blend is a define (LAG_BLEND).
    int k = 1;
    while (width % (2 * k) == 0 && height % (2 * k) == 0 && std::min(width, height) / (2 * k) >= 16) k *= 2;
    std::vector<Scene> all = oneEditAway(scene);
    all.insert(all.begin(), scene);
    int programs = 0;
    for (Scene s : all) {
        if (stop && stop()) break;
        if (s.haloSettings.referenceSize > 0) s.haloSettings.referenceSize = std::max(1, s.haloSettings.referenceSize / k);
        const FrameStats st = renderer.render(s, width / k, height / k);
        programs = st.programs;
        if (features) features->push_back(st.features);
    }
    return programs;
}

} // namespace halo
