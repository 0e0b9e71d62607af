#pragma once
// A figure as SVG for Inkscape or Illustrator: the rendering as an embedded PNG (base64 in the
// file, so the SVG can be moved alone), and the annotations (Annotations.h) over it as vector
// shapes a person can move: each callout a group of its leader (a <path>), its anchor's dot and
// its name (a <text>), the scale bar and the letters; all on the figure's pixel grid, with the
// geometry of the raster's annotations (one layout draws both).
#include <string>

#include "halo/Annotations.h"
#include "halo/Image.h"

namespace halo {

/// The SVG text of a figure: `png` the bytes of its PNG (the figure without annotations), the
/// layout's width x height in pixels.
std::string figureSvg(const std::string& png, const AnnotationLayout& layout);

/// Writes figureSvg of `figure` (premultiplied, bottom-up, the layout's size) encoded as PNG
/// with `options` (RGB: a CMYK profile is ignored); atomically. Throws InputError naming the
/// file when the write fails.
void writeFigureSvg(const std::string& path, const Image& figure, const AnnotationLayout& layout,
                    const ImageWriteOptions& options = {});

/// Text with &, <, >, " and ' escaped for XML.
std::string xmlEscape(const std::string& s);

} // namespace halo
