#include "halo/TiledRender.h"

#include "halo/Error.h"
#include "halo/FrameSetup.h"
#include "halo/Scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace halo {

namespace {
int roundUp(int v, int m) { return (v + m - 1) / m * m; }

} // namespace

TileLayout tileLayout(const Scene& scene, int width, int height, int maxTile) {
    if (width < 1 || height < 1) throw RenderError("a figure must be at least 1x1");
    if (maxTile < 16) throw RenderError("tiles must be at least 16 pixels a side (asked for " + std::to_string(maxTile) + ")");
    // Each group of four halos adds about 64 bytes a pixel to a frame's targets (A twice, S, the
    // chunk's seeds) to the 120 of one group: with more groups tiles shrink so that a tile holds
    // about what a one-group tile of maxTile does.
    int groups = 1;
    for (std::size_t j = 0; j < scene.halos.size() && j < std::size_t(kMaxHalos); ++j)
        if (scene.halos[j].draws()) groups = int(j) / kHaloGroupSize + 1;
    if (groups > 1) maxTile = std::max(16, int(maxTile * std::sqrt(120.0 / (56.0 + 64.0 * groups))));
    TileLayout t;
    if (width <= maxTile && height <= maxTile) {
        t.core = std::max(width, height);
        return t;
    }
    const HaloFieldLayout field = haloFieldLayout(scene.haloSettings, width, height);
    t.align = fieldAlignment(field.scaleQ64);
    if (scene.activeHaloCount() > 0) {
        // What a kept pixel's halo depends on, in field pixels: the seed gradient (1), the N
        // spreading passes (2^N - 1), the bilinear read (1), and one to spare.
        const int reach = (1 << field.passes) + 2;
        t.margin = roundUp(int(std::ceil(reach * field.scale())), t.align);
    }
    t.core = (maxTile - 2 * t.margin) / t.align * t.align;
    if (t.core < t.align || t.core < 8)
        throw RenderError("tiles of " + std::to_string(maxTile) + " pixels leave no room inside the halos' reach of " +
                          std::to_string(t.margin) + " pixels; use larger tiles or fewer spreading passes");
    t.columns = (width + t.core - 1) / t.core;
    t.rows = (height + t.core - 1) / t.core;
    return t;
}

int untiledSupersample(const Scene& scene, int width, int height, int k, int maxTile) {
    if (k <= 1 || tileLayout(scene, width, height, maxTile).tiled()) return 1;
    return tileLayout(scene, width * k, height * k, maxTile).tiled() ? 1 : k;
}

void renderTiled(Renderer& renderer, const Scene& scene, int width, int height, const TileOptions& options,
                 const std::function<void(const Image& band)>& band) {
    const TileLayout t = tileLayout(scene, width, height, options.maxTile);
    const int count = t.columns * t.rows;
    int done = 0;
    RenderOptions ro;
    ro.progress = [&](double f) { return !options.progress || options.progress((done + f) / count); };
    if (!t.tiled()) {
        ro.supersample = untiledSupersample(scene, width, height, options.supersample, options.maxTile);
        renderer.render(scene, width, height, ro);
        band(renderer.readImage());
        return;
    }
    for (int r = t.rows - 1; r >= 0; --r) {  // the top band first (rows are bottom-up)
        const int y0 = r * t.core, y1 = std::min(height, y0 + t.core);
        Image out(width, y1 - y0);
        for (int c = 0; c < t.columns; ++c, ++done) {
            const int x0 = c * t.core, x1 = std::min(width, x0 + t.core);
            const int wx0 = std::max(0, x0 - t.margin), wx1 = std::min(width, x1 + t.margin);
            const int wy0 = std::max(0, y0 - t.margin), wy1 = std::min(height, y1 + t.margin);
            ro.window = {width, height, wx0, wy0};
            renderer.render(scene, wx1 - wx0, wy1 - wy0, ro);
            const Image tile = renderer.readImage();
            for (int y = y0; y < y1; ++y)
                std::memcpy(out.at(x0, y - y0), tile.at(x0 - wx0, y - wy0), sizeof(float) * 4 * std::size_t(x1 - x0));
        }
        band(out);
    }
    if (options.progress) options.progress(1.0);
}

Image renderTiledImage(Renderer& renderer, const Scene& scene, int width, int height, const TileOptions& options) {
    Image all(width, height);
    int top = height;  // bands arrive top first
    renderTiled(renderer, scene, width, height, options, [&](const Image& b) {
        top -= b.height;
        std::memcpy(all.at(0, top), b.pixels.data(), b.pixels.size() * sizeof(float));
    });
    return all;
}

} // namespace halo
