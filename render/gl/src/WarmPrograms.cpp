#include "halo/WarmPrograms.h"

#include "halo/Error.h"
#include "halo/Scene.h"
#include "halo/SceneIO.h"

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

std::vector<Scene> templateScenes(const Scene& scene) {
    std::vector<Scene> out;
    for (const std::string& name : builtinPresetNames()) {
        Scene t = scene;
        applyPreset(t, builtinPreset(name));
        out.push_back(std::move(t));
    }
    return out;
}

int warmPrograms(Renderer& renderer, const Scene& scene, int width, int height, const WarmOptions& options) {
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
    const std::size_t own = all.size();  // the frames after these are the templates'
    if (options.templates) {
        std::vector<Scene> t = templateScenes(scene);
        all.insert(all.end(), std::make_move_iterator(t.begin()), std::make_move_iterator(t.end()));
    }
    // Asked between chunks too: a frame that compiles four programs (a template of 16 halos)
    // took 0.9 s on llvmpipe, and a program is compiled when a frame begins and made into
    // llvmpipe's code at its first draw, in some chunk. Cancelled there, the frame has compiled
    // what it drew, and the next warm-up renders it again (without compiling that).
    RenderOptions ro;
    if (options.stop) ro.progress = [&](double) { return !options.stop(); };
    int programs = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (options.stop && options.stop()) break;
        Scene& s = all[i];
        if (s.haloSettings.referenceSize > 0) s.haloSettings.referenceSize = std::max(1, s.haloSettings.referenceSize / k);
        try {
            const FrameStats st = renderer.render(s, width / k, height / k, ro);
            programs = st.programs;
            if (options.features) options.features->push_back(st.features);
        } catch (const Cancelled&) {
            break;
        } catch (const Error&) {
            // A template this scene cannot show (the GPU lacks what it needs) has no programs to
            // warm: the user who applies it sees why. The scene's own frames say why they fail.
            if (i < own) throw;
        }
    }
    return programs;
}

} // namespace halo
