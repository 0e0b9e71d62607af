#pragma once
// What a figure carries for print besides the rendering (Scene::annotations): a scale bar, the
// patient directions at its edges, callouts. Their places are laid out once for a figure size
// (layoutAnnotations, from a small preview of the figure for where its content lies) and then
// drawn from that layout into the flat figure, into every band of a tiled one, into a layer of
// their own, over the studio's view, or written as SVG: every output shows the same geometry.
//
// Coordinates here are the whole figure's pixels, top-down: x to the right, y down, the top-left
// pixel spanning [0,1] x [0,1]. Text is set in DejaVu Sans (Debian's fonts-dejavu-core) through
// OpenImageIO's FreeType text rendering.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "halo/Image.h"

namespace halo {

struct Camera;
struct Scene;

/// The font file figures set their text in (DejaVu Sans, or its bold). Throws RenderError naming
/// the path when the font is not installed.
std::string figureFontPath(bool bold = false);

/// A line of text's extent at a size (pixels per em): advance width, ascent above and descent
/// below the baseline, in pixels.
struct TextExtent {
    double width = 0, ascent = 0, descent = 0;
};
TextExtent measureText(const std::string& text, double sizePx, bool bold = false);

/// Anti-aliased drawing over a figure or over a band of its rows, in the whole figure's top-down
/// coordinates. The band is premultiplied RGBA, rows bottom-up like every Image, and holds the
/// figure's rows bandTop .. bandTop + band.height - 1 (counted from the top). What falls outside
/// the band is clipped, so drawing the same things into every band draws the whole figure.
/// Colours are straight RGBA; each shape is composited "over" with its coverage.
class Canvas {
public:
    Canvas(Image& band, int bandTop = 0) : img_(band), top_(bandTop) {}
    void fillRect(glm::dvec2 lo, glm::dvec2 hi, glm::dvec4 rgba);
    /// A straight line of a width with square-cut ends at a and b.
    void line(glm::dvec2 a, glm::dvec2 b, double width, glm::dvec4 rgba);
    void disc(glm::dvec2 centre, double radius, glm::dvec4 rgba);
    /// Text with its left end at leftBaseline.x and its baseline at leftBaseline.y.
    void text(const std::string& s, glm::dvec2 leftBaseline, double sizePx, glm::dvec4 rgba, bool bold = false);

private:
    void blend(int x, int yTopDown, double coverage, const glm::dvec4& rgba);
    Image& img_;
    int top_;
};

/// A text placed in a figure: its left end and baseline, its size and weight.
struct PlacedText {
    std::string text;
    glm::dvec2 pos{0, 0};
    double sizePx = 0;
    bool bold = false;
    TextExtent extent;  ///< measureText of it
    /// Its box, top-down: [pos.x, pos.x + width] x [pos.y - ascent, pos.y + descent].
    glm::dvec2 boxLo() const { return {pos.x, pos.y - extent.ascent}; }
    glm::dvec2 boxHi() const { return {pos.x + extent.width, pos.y + extent.descent}; }
};

/// A callout as laid out: the name, the leader line from the text to the anchor's pixel.
struct PlacedCallout {
    std::string name;
    PlacedText label;
    std::vector<glm::dvec2> leader;  ///< polyline, first point at the text, last at the anchor
    glm::dvec2 anchorPx{0, 0};
};

/// Where everything goes in a figure of width x height pixels.
struct AnnotationLayout {
    int width = 0, height = 0;
    double textPx = 0;                  ///< the text size of the annotations
    double lineWidth = 1;               ///< bars and leader lines
    glm::dvec4 ink{0, 0, 0, 1};         ///< straight RGBA: dark on a light background, else light
    double margin = 0;                  ///< inset of the bar and letters from the figure's edges
    /// The figure's content (pixels that differ from the background), top-down; the whole
    /// figure when no preview was given.
    glm::dvec2 contentLo{0, 0}, contentHi{0, 0};

    bool scaleBar = false;
    glm::dvec2 barLo{0, 0}, barHi{0, 0};  ///< the bar's rectangle
    PlacedText barLabel;                  ///< "50 mm" (perspective: "50 mm at the focus depth")
    double barPixels = 0;                 ///< the bar's length: mm x figurePixelsPerMm

    std::vector<PlacedText> letters;      ///< patient directions at the edges' middles
    std::vector<PlacedCallout> callouts;
    std::vector<std::string> notes;       ///< what was left out and why (printed as warnings)
};

/// Pixels per millimetre in a width x height figure at the camera's target depth: everywhere for
/// an orthographic camera (the shorter side spans orthoHeight), at the target's depth only for a
/// perspective one.
double figurePixelsPerMm(const Camera& camera, int width, int height);

/// The patient direction of a unit world vector (world is LPS: x left, y posterior, z superior)
/// as one to three letters, the larger components first: only those more than 22.5 degrees from
/// perpendicular count ("L", "LA", ...).
std::string patientDirection(glm::dvec3 worldDirection);

struct AnnotationInputs {
    /// Whether the patient directions are known (sceneOrientationKnown): letters are left out
    /// otherwise, with a note.
    bool orientationKnown = true;
    /// The figure at any size of the same aspect (premultiplied, bottom-up), to find where its
    /// content lies; null: the whole figure counts as content.
    const Image* preview = nullptr;
};

/// Lays out the scene's scale bar and orientation letters for a width x height figure. Callouts
/// are laid out by layoutCallouts (Callouts.h) into the same layout. Throws InputError when the
/// scale bar cannot fit (longer than 80% of the figure's width).
AnnotationLayout layoutAnnotations(const Scene& scene, int width, int height, const AnnotationInputs& in);

/// Draws a layout over a figure or a band of it.
void drawAnnotations(Canvas& canvas, const AnnotationLayout& layout);

/// The annotations alone as a premultiplied layer of the layout's size ("Annotations" of a
/// layered export).
Image annotationLayer(const AnnotationLayout& layout);

} // namespace halo
