#pragma once
// Figure sheets ("halo-studio-sheet"): two or more panels of one figure, side by side or in a
// grid, as the paper's figures 6 to 10 are: (a) without halos, (b) with them, (c) from another
// side, all at the same panel size and lettered. Each panel is a scene file or the base scene
// (halo-render's --scene/--volume/--preset, the studio's current scene) with a few overrides.
// This file holds the model, its JSON and the geometry of the layout; rendering a sheet is
// SheetRender.h (halo_render). Reading validates everything before anything is returned.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "halo/Image.h"
#include "halo/PrintSize.h"
#include "halo/SceneIO.h"

namespace halo {

constexpr const char* kSheetFormat = "halo-studio-sheet";
/// Version 1: columns, panelSize, gutter, letters, letterStyle, background, print, panels.
constexpr int kSheetVersion = 1;
/// Letters run a to z: a figure of more panels is several figures.
constexpr int kMaxSheetPanels = 26;
/// A panel is rendered in one piece (no tiles), so a side is at most one render tile.
constexpr int kMaxSheetPanelSide = 4096;

/// "(a)" (the default), "a" or "A".
enum class LetterStyle { Parenthesised, Lower, Upper };

struct SheetPanel {
    /// A scene file (absolute, or relative to the sheet's folder when read from a file); empty:
    /// the base scene.
    std::string scene;
    /// Overrides, applied to the panel's scene as halo-render's options of the same meaning
    /// are: --no-halos, --preset NAME|FILE, --view NAME.
    bool noHalos = false;
    std::string preset;  ///< a built-in template's name, or a preset file (resolved like scene)
    std::string view;    ///< a standard view (anterior, posterior, left, right, superior, inferior)
    std::string caption; ///< a line of text under the panel; none when empty
    bool operator==(const SheetPanel&) const = default;
};

struct FigureSheet {
    std::vector<SheetPanel> panels;
    int columns = 0;  ///< 0: all panels in one row
    int panelWidth = 512, panelHeight = 512;
    int gutter = 16;  ///< pixels of background between panels
    bool letters = true;
    LetterStyle letterStyle = LetterStyle::Parenthesised;
    glm::dvec3 background{1, 1, 1};  ///< the gutter's and the captions' colour (opaque RGB)
    /// Optional: the whole sheet's size on paper. The panels shrink or grow (keeping panelSize's
    /// aspect) so the sheet is that wide (or high) at the dpi, which is written into the file
    /// (a dpi alone is only written).
    PrintSize print;
    /// The colour profiles of ImageWriteOptions: sRGB embedded (default), or a CMYK separation
    /// through this output profile (TIFF only; resolved like scene).
    bool srgbProfile = true;
    std::string cmykProfile;
    bool operator==(const FigureSheet& o) const {
        return panels == o.panels && columns == o.columns && panelWidth == o.panelWidth && panelHeight == o.panelHeight &&
               gutter == o.gutter && letters == o.letters && letterStyle == o.letterStyle && background == o.background &&
               print.widthMm == o.print.widthMm && print.heightMm == o.print.heightMm && print.dpi == o.print.dpi &&
               srgbProfile == o.srgbProfile && cmykProfile == o.cmykProfile;
    }
};

/// Parses a sheet. `origin` names the file in messages; `baseDir` resolves relative scene and
/// preset paths. Throws InputError naming origin and the JSON path of the bad field
/// ("sheet.json: $.panels[1].view: 'frontal' is not a view ..."); unknown keys are warnings in
/// `report`.
FigureSheet sheetFromJson(const std::string& text, const std::string& origin, const std::string& baseDir = "",
                          ReadReport* report = nullptr);
FigureSheet readSheetFile(const std::string& path, ReadReport* report = nullptr);
/// Serialises at the current version; paths relative to baseDir when they can be.
std::string sheetToJson(const FigureSheet& s, const std::string& baseDir = "");
void writeSheetFile(const std::string& path, const FigureSheet& s);

/// The sheet's dpi and profiles over a writer's options (the command line's); the alpha and the
/// scene metadata are cleared: a sheet is opaque, and not one scene to reopen.
void applySheetPrint(const FigureSheet& s, ImageWriteOptions& o);

/// The panel's letter: "(a)", "a" or "A" for panel 0.
std::string panelLetter(int index, LetterStyle style);

/// Where the panels go. Coordinates are the sheet's pixels, top-down (x right, y down).
/// The size of panel letters and captions as a fraction of a panel's shorter side: 1/22, so a
/// panel of 85 mm gives letters of about 3.9 mm (11 pt), the size journals ask for (8 to 12 pt).
constexpr double kSheetTextFraction = 1.0 / 22;

struct SheetLayout {
    int width = 0, height = 0;
    int columns = 0, rows = 0;
    int panelWidth = 0, panelHeight = 0;  ///< after the print size, if any
    int captionHeight = 0;                ///< a band under each row of panels when any has a caption
    double textPx = 0;                    ///< letters' and captions' size: kSheetTextFraction of the shorter side
    std::vector<glm::ivec2> origins;      ///< each panel's top-left pixel
};
/// Throws InputError when the print size cannot be met (panels would be under 16 pixels).
SheetLayout layoutSheet(const FigureSheet& s);

} // namespace halo
