#pragma once
// Handles for the cuts in the view: the crop box's six faces and the clip planes, as points on
// the screen with the way a drag moves them along their normals. The studio's Cut tool draws
// and drags them; they live here, without Qt, so they are tested headless.
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace halo {

class Volume;
struct Scene;

struct CutHandle {
    enum class Kind { CropFace, Plane };
    Kind kind = Kind::CropFace;
    int index = 0;            ///< crop face: axis * 2 + (1 for the upper face); plane: its index
    glm::dvec2 screen{0};     ///< where it is drawn, view pixels (bottom-up)
    /// View pixels the handle moves per mm along its normal (outwards for a crop face, into
    /// the cut-away side for a plane). A normal that faces the viewer gets "up" instead.
    glm::dvec2 pxPerMm{0};
};

/// The handles of the crop box's faces and of the enabled clip planes in a width x height view.
std::vector<CutHandle> cutHandles(const Scene& scene, const Volume& volume, int width, int height);

/// The crop box's twelve edges in view pixels (bottom-up), for drawing.
std::vector<std::pair<glm::dvec2, glm::dvec2>> cropBoxEdges(const Scene& scene, const Volume& volume, int width,
                                                            int height);

/// The handle nearest to a view position within `radius` pixels; -1 when none is.
int nearestCutHandle(const std::vector<CutHandle>& handles, glm::dvec2 at, double radius);

/// Moves a handle by a drag of `dragPx` view pixels (bottom-up): along its normal by the drag's
/// part along the handle's screen direction. A crop face stays inside the volume's box and at
/// least 1% of it from the opposite face.
void dragCutHandle(Scene& scene, const Volume& volume, const CutHandle& handle, glm::dvec2 dragPx);

} // namespace halo
