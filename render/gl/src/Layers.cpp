#include "halo/Layers.h"

#include "halo/Halo.h"
#include "halo/Renderer.h"
#include "halo/Scene.h"

#include <string>
#include <utility>

namespace halo {

std::vector<Layer> renderLayers(Renderer& renderer, const Scene& scene, int width, int height,
                                const TileOptions& options) {
    Scene base = scene;
    base.render.transparentBackground = false;
    base.render.background.a = 1.0;
    std::vector<int> halos;  // the halos that draw, in channel order
    for (int j = 0; j < int(base.halos.size()) && j < kMaxHalos; ++j)
        if (base.halos[j].draws()) halos.push_back(j);
    const int renders = int(halos.size()) + 1;
    int done = 0;
    auto render = [&](const Scene& s) {
        TileOptions o = options;
        o.progress = [&](double f) { return !options.progress || options.progress((done + f) / renders); };
        Image img = renderTiledImage(renderer, s, width, height, o);
        ++done;
        return img;
    };
    std::vector<Layer> layers;
    Image bg(width, height);
    for (std::size_t i = 0; i < bg.pixels.size(); i += 4)
        for (int c = 0; c < 3; ++c) bg.pixels[i + c] = float(base.render.background[c]);
    for (std::size_t i = 3; i < bg.pixels.size(); i += 4) bg.pixels[i] = 1.0f;
    layers.push_back({"Background", std::move(bg)});
    Scene plain = base;
    for (auto& h : plain.halos) h.enabled = false;
    Scene volumeOnly = plain;
    volumeOnly.render.transparentBackground = true;
    layers.push_back({"Volume", render(volumeOnly)});
    Image below = flattenLayers(layers);  // the figure without halos, exactly as the layers give it
    Scene upTo = plain;
    for (int j : halos) {
        upTo.halos[std::size_t(j)].enabled = true;
        Image above = render(upTo);
        const std::string name = base.halos[std::size_t(j)].name.empty() ? "Halo " + std::to_string(j + 1)
                                                                          : base.halos[std::size_t(j)].name;
        layers.push_back({"Halo: " + name, differenceLayer(below, above)});
        below = std::move(above);
    }
    if (options.progress) options.progress(1.0);
    return layers;
}

} // namespace halo
