#pragma once
// Rendering a figure sheet (FigureSheet.h): each panel exactly as a standalone halo-render of
// its scene at the panel size would render it (the same completeScene, applyPreset and standard
// views, the same Renderer call), placed on the sheet with its gutters, lettered in its top-left
// corner and captioned under it.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "halo/Annotations.h"
#include "halo/FigureSheet.h"
#include "halo/Image.h"
#include "halo/LabelMap.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

namespace halo {

class Renderer;

/// The scene panels without a scene file of their own start from, before completeScene: what
/// halo-render built from --scene/--volume/--preset and its options, or the studio's scene with
/// a report that says it gave the transfer function and the camera.
struct SheetBase {
    Scene scene;
    ReadReport report;
    /// The base scene's volume and labels when already loaded (the studio's): panels of the same
    /// volume source use them instead of loading it again.
    std::shared_ptr<const Volume> volume;
    std::shared_ptr<const LabelMap> labels;
};

/// A panel ready to render: its complete scene at the panel size, its volume (shared by the
/// panels of the same volume source) and labels.
struct SheetPanelInput {
    Scene scene;
    std::shared_ptr<const Volume> volume;
    std::shared_ptr<const LabelMap> labels;
    std::string what;  ///< "the base scene, no halos", for progress
};

/// Reads every panel's scene file and preset and applies its overrides (nothing is loaded until
/// all of them are read), then loads each distinct volume once and completes the scenes. `base`
/// may be null when every panel names its scene. Throws InputError naming the sheet file and the
/// panel's JSON path. Warnings (unknown keys of panel scenes, labels) go to `warn`.
std::vector<SheetPanelInput> prepareSheetPanels(const FigureSheet& sheet, const std::string& sheetOrigin,
                                                const SheetBase* base, const SheetLayout& layout,
                                                const std::function<void(const std::string&)>& log = {},
                                                const std::function<void(const std::string&)>& warn = {});

struct SheetRender {
    Image image;  ///< opaque premultiplied RGBA, bottom-up, layout.width x layout.height
    SheetLayout layout;
    std::vector<PlacedText> letters;   ///< in the sheet's top-down pixels, one a panel when lettered
    std::vector<PlacedText> captions;
};

/// Renders the panels with `r` (its volume and labels are set per panel), each with its scene's
/// annotations as a standalone figure has them, and composes the sheet. `onPanel(i, n)` is
/// called before panel i is rendered; what the annotations left out goes to `warn`. Throws
/// RenderError, or InputError naming the panel when its scale bar does not fit.
SheetRender renderSheet(Renderer& r, const FigureSheet& sheet, const SheetLayout& layout,
                        const std::vector<SheetPanelInput>& panels,
                        const std::function<void(int, int)>& onPanel = {},
                        const std::function<void(const std::string&)>& warn = {});

/// Places the rendered panel images (each layout.panelWidth x panelHeight, bottom-up) on the
/// sheet and draws the letters and captions: the part of renderSheet after the rendering.
SheetRender composeSheet(const FigureSheet& sheet, const SheetLayout& layout, const std::vector<Image>& panelImages);

} // namespace halo
