#pragma once
// Rendering a figure's layers (LayeredImage.h says what the layers are and writes them).
#include <vector>

#include "halo/LayeredImage.h"
#include "halo/TiledRender.h"

namespace halo {

class Renderer;
struct Scene;

/// Renders the figure's layers (tiled like any figure). The background is the scene's colour
/// (also when it asks for a transparent one: hide the layer in the paint program).
std::vector<Layer> renderLayers(Renderer& renderer, const Scene& scene, int width, int height,
                                const TileOptions& options = {});

} // namespace halo
