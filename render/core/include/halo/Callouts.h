#pragma once
// Callouts from a label map (Scene::annotations.callouts): a structure's name beside the figure
// with a leader line to a point of its visible surface.
//
// Anchors. Rays are cast on a grid over the view (kCalloutSearchSize pixels on the longer side,
// the figure's aspect), with the renderer's sampling, the transfer function and the label styles
// (hidden, faded, solid). A pixel shows the label that contributes most of its opacity (each
// sample's front-to-back weight split among the labels of its 8 voxels by their trilinear weight
// times their own opacity), when that is at least kCalloutMinShare: so a solid structure behind a
// faint haze of other labels is what the pixel shows. The hit point is where that label's share
// along the ray reaches half of its total: its surface along the ray. A label's anchor is the
// hit point of its pixel deepest inside its visible region (largest distance to a pixel that
// does not show it; ties: nearest the region's centroid, then the first in row order), kept as a
// 3D point so a small camera change keeps it on the structure (projectToView).
//
// Layout (layoutCallouts): each name goes to the left or the right column by its anchor's side
// of the content's centre. A column stands outside the content (AnnotationLayout::contentLo/Hi),
// its texts aligned at its inner edge; where the room beside the content is too narrow, it
// stands at the figure's edge over the background instead. Within a column the names are sorted
// by their anchors' y and placed as near their anchors' heights as they can be with at least a
// gap between boxes (least squares in that order: pool-adjacent-violators on y minus the boxes
// above). Leaders run straight from a text's inner end to its anchor. Then any two leaders of a
// column that cross exchange their slots (each exchange shortens the leaders' total length, so
// it ends), so no two leaders of a column cross; the columns' leaders stay on their own sides of
// the centre. Where a column would not hold its names at the layout's text size they are set
// smaller (kCalloutMinTextScale); names that fit nowhere even so are left out with a note.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "halo/Annotations.h"
#include "halo/Scene.h"

namespace halo {

class Volume;
class LabelMap;

/// The longer side (pixels) of the grid anchors are searched on.
constexpr int kCalloutSearchSize = 192;
/// A pixel shows a label when that label gives at least this much of the pixel's opacity.
constexpr double kCalloutMinShare = 0.25;
/// Names are set at the layout's text size, or smaller down to this fraction of it (at least
/// 8 px) where a column would not hold them all.
constexpr double kCalloutMinTextScale = 0.6;
/// `--callouts visible` takes every label that shows on at least this many grid pixels.
constexpr int kCalloutMinPixels = 16;

/// What the ray through a pixel shows: the label (the map's dense index; 0 the background) that
/// contributes most of its opacity, its share, and where along the ray that label's share reaches
/// half of its total (world mm).
struct LabelHit {
    int label = 0;
    double share = 0;
    glm::dvec3 world{0};
};

/// Casts the ray through pixel position (x, y) of a width x height view (bottom-up, pixel centres
/// at +0.5) with the renderer's sampling, transfer function, clipping and label styles. Nothing
/// when the ray misses the volume or no label gives kCalloutMinShare of its opacity.
std::optional<LabelHit> pickLabel(const Volume& volume, const Scene& scene, const LabelMap& labels, double x,
                                  double y, int width, int height);

/// The dense index of a callout's label: by value when set, else by name (exact, then ignoring
/// case). Throws InputError naming the label and suggesting the map's closest names.
int resolveCalloutLabel(const LabelMap& labels, const Callout& callout);

/// `--callouts NAME[,NAME...]` or `visible`: the callouts of names (resolved, with the table's
/// spelling and value), or of every label showing on at least kCalloutMinPixels pixels of the
/// view (`visible`, in value order). Throws InputError for an unknown name.
std::vector<Callout> calloutsFor(const std::string& list, const Volume& volume, const Scene& scene,
                                 const LabelMap& labels);

/// Places the anchor of every callout of the scene that has none, from the view at the aspect of
/// width x height. A callout whose label does not show, or that the map does not hold, is left
/// unanchored, with a note naming it.
void placeCalloutAnchors(Scene& scene, const Volume& volume, const LabelMap& labels, int width, int height,
                         std::vector<std::string>& notes);

/// Lays out the anchored callouts of the scene into layout.callouts (the method is above), for
/// the layout's figure size; what does not fit goes to layout.notes.
void layoutCallouts(AnnotationLayout& layout, const Scene& scene, const Volume& volume);

/// One callout to lay out: the name and where its leader ends (figure pixels, top-down).
struct CalloutTarget {
    std::string name;
    glm::dvec2 anchorPx{0};
};
/// The layout itself, on anchors given in figure pixels (layoutCallouts projects the scene's).
void layoutCalloutTargets(AnnotationLayout& layout, const std::vector<CalloutTarget>& targets);

/// What the CLI and the studio call after layoutAnnotations: anchors placed where missing
/// (placeCalloutAnchors, for the layout's size; its notes go to `notes`), then laid out
/// (layoutCallouts; what does not fit goes to layout.notes).
void placeAndLayoutCallouts(Scene& scene, const Volume& volume, const LabelMap& labels, AnnotationLayout& layout,
                            std::vector<std::string>& notes);

/// The radius of the dot at a callout's anchor (figure pixels).
/// As drawAnnotations draws it (Annotations.cpp).
inline double calloutDotRadius(const AnnotationLayout& layout) { return std::max(1.5, layout.lineWidth * 1.5); }

/// Whether segments a-b and c-d cross (share a point), for the layout and its tests.
bool segmentsCross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d);

} // namespace halo
