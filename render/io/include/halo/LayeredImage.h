#pragma once
// Layered figures for finishing in a paint program (GIMP, Krita, Photoshop, Affinity): the
// background, the volume without halos, and one layer per halo, bottom to top. Every layer is
// premultiplied RGBA composited with "normal" (over); composited in order they give back the
// flat figure. A halo's layer is what that halo changes: the figure with halos 1..k against
// the figure with halos 1..k-1, as the least opaque layer that turns one into the other (a
// dark depth halo becomes black at the opacity it darkens by, a glow its colour where it
// glows), so a layer's opacity slider scales its halo. Exact over the exported background.
// The layers and their files; rendering them is Layers.h's renderLayers.
#include <string>
#include <vector>

#include "halo/Image.h"

namespace halo {

struct Layer {
    std::string name;
    Image image;  ///< premultiplied RGBA, bottom-up
};

/// The layer that composited over `below` gives `above` (both opaque, premultiplied).
Image differenceLayer(const Image& below, const Image& above);

/// The layers composited bottom to top with "over": the flat figure.
Image flattenLayers(const std::vector<Layer>& layers);

/// Writes the layers into one file: a multi-page TIFF (16 bit, one named page a layer, as GIMP
/// opens them with "Open pages as layers") or a multi-part OpenEXR (half, one named part a
/// layer). Each layer's name goes into tiff:PageName / the EXR part name, its blend mode into
/// "HaloStudio:BlendMode". Every TIFF page carries the sRGB profile; with `dpi` > 0 every page
/// or part carries that resolution (TIFF X/YResolution in inches; EXR XResolution, YResolution
/// and HaloStudio:DPI). Throws InputError naming the file.
void writeLayeredImage(const std::string& path, const std::vector<Layer>& layers, const std::string& sceneJson = {},
                       double dpi = 0);

/// True for the extensions writeLayeredImage takes (.tif, .tiff, .exr).
bool isLayeredImageExtension(const std::string& path);

/// Reads the layers of a file writeLayeredImage wrote (for tests and checks). Throws InputError.
std::vector<Layer> readLayeredImage(const std::string& path);

} // namespace halo
