#pragma once
// Figures larger than one GL frame (the viewport limit, or the memory a frame's targets take)
// render in tiles. Each tile is a window of the full image (FrameWindow): the same rays, the
// same halo field grid and reach, the same cut fade; it renders with a margin as wide as the
// halos' reach, so no seam shows, and keeps its core. The figure comes out in full-width bands
// from the top down, the order image files are written in, so it never has to exist whole.
#include <functional>

#include "halo/Image.h"
#include "halo/Renderer.h"

namespace halo {

struct Scene;

/// The longest tile side (margins included) unless asked otherwise: a 4096^2 frame's targets
/// take about 2 GiB; larger figures render in tiles of this size.
constexpr int kDefaultMaxTile = 4096;

struct TileOptions {
    /// Longest tile side in pixels, margins included, for scenes of up to four halos; scenes with
    /// more groups of four take smaller tiles of about the same memory (tileLayout).
    int maxTile = kDefaultMaxTile;
    std::function<bool(double)> progress;       ///< fraction of the figure; false cancels (Cancelled)
    /// RenderOptions::supersample for a figure that fits one frame at this many times its size
    /// (untiledSupersample); a tiled figure is not supersampled.
    int supersample = 1;
};

struct TileLayout {
    int core = 0;      ///< side of the part of a tile that is kept (a multiple of align)
    int margin = 0;    ///< pixels rendered around it (the halos' reach, a multiple of align)
    int align = 1;     ///< tiles start on multiples of this (the halo field's pixel grid)
    int columns = 1, rows = 1;
    bool tiled() const { return columns * rows > 1; }
};

/// How a width x height figure of `scene` splits into tiles of at most maxTile pixels a side.
/// Throws RenderError when the halos' reach leaves no room for a tile's core.
TileLayout tileLayout(const Scene& scene, int width, int height, int maxTile);

/// `k` where a width x height figure of `scene` renders untiled at k times its size on each axis
/// (within maxTile, as tileLayout splits), else 1: tiles are 4096 by default, far above any
/// reference size below which exports supersample (exportSupersample in Scene.h).
int untiledSupersample(const Scene& scene, int width, int height, int k, int maxTile);

/// Renders the figure tile by tile; `band` receives full-width bands (bottom-up images) from
/// the top of the figure down. An untiled figure is one band. Throws RenderError, Cancelled.
void renderTiled(Renderer& renderer, const Scene& scene, int width, int height, const TileOptions& options,
                 const std::function<void(const Image& band)>& band);

/// The same, put together into one image.
Image renderTiledImage(Renderer& renderer, const Scene& scene, int width, int height, const TileOptions& options = {});

} // namespace halo
