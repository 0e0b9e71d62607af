#include "halo/AnnotatedRender.h"

#include "halo/Renderer.h"
#include "halo/Scene.h"

#include <algorithm>
#include <cmath>

namespace halo {

AnnotationLayout planAnnotations(Renderer& r, const Scene& scene, int width, int height, bool orientationKnown) {
    AnnotationInputs in;
    in.orientationKnown = orientationKnown;
    Image preview;
    const bool autoCorner = scene.annotations.scaleBarMm > 0 && scene.annotations.scaleBarCorner == FigureCorner::Auto;
    if (autoCorner || !scene.annotations.callouts.empty()) {
        // Only the automatic corner and the callouts look at the content. Halo widths are set at
        // the reference size, so the preview shows the figure's halos too.
        const double f = double(kAnnotationPreviewSize) / std::max(width, height);
        const int pw = std::max(1, int(std::lround(width * std::min(1.0, f))));
        const int ph = std::max(1, int(std::lround(height * std::min(1.0, f))));
        r.render(scene, pw, ph);
        preview = r.readImage();
        in.preview = &preview;
    }
    return layoutAnnotations(scene, width, height, in);
}

} // namespace halo
