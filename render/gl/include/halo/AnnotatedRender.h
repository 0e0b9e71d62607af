#pragma once
// Annotations (Annotations.h) for a figure the GL renderer makes: laid out from a small preview
// of the figure, so every output of that figure (flat, tiled bands, layers, SVG) places them alike.
#include "halo/Annotations.h"

namespace halo {

class Renderer;
struct Scene;

/// The longest side of the preview planAnnotations renders.
constexpr int kAnnotationPreviewSize = 192;

/// The scene's annotations laid out for a width x height figure, from a preview of the same
/// aspect, at most kAnnotationPreviewSize pixels a side, rendered with `renderer` (its volume and
/// labels set), for where the figure's content lies. Throws InputError (a scale bar that does
/// not fit) or what Renderer::render throws.
AnnotationLayout planAnnotations(Renderer& renderer, const Scene& scene, int width, int height, bool orientationKnown);

} // namespace halo
