#include "halo/SceneSetup.h"

#include "halo/DemoVolume.h"
#include "halo/VolumeIO.h"

#include <algorithm>
#include <climits>
#include <cmath>

namespace halo {

std::shared_ptr<Volume> loadSceneVolume(const VolumeSource& src, const std::function<bool(double)>& progress,
                                        std::string* notes, const LoadOptions& options) {
    if (src.path.empty()) return std::make_shared<Volume>(makeDemoVolume(src.demoSize));
    LoadOptions opt = options;
    opt.progress = progress;
    if (opt.dicomSeries.empty()) opt.dicomSeries = src.series;
    opt.colorScalar = src.colorScalar;
    if (opt.downsample <= 1) opt.downsample = std::max(1, src.downsample);  // the caller's factor, else the scene's
    VolumeInfo info;
    auto v = std::make_shared<Volume>(loadVolume(src.path, opt, &info));
    if (notes)
        for (const auto& n : info.notes) *notes += n + "\n";
    return v;
}

std::shared_ptr<LabelMap> loadSceneLabels(const LabelSettings& ls, const Volume& scan,
                                          const std::function<bool(double)>& progress, std::string* notes) {
    if (ls.path.empty()) return nullptr;
    LabelLoadOptions o;
    o.tables = ls.tables;
    o.progress = progress;
    o.scan = &scan;  // a DICOM SEG is placed on the scan's grid (conformLabelGrid then keeps it as is)
    auto m = std::make_shared<LabelMap>(conformLabelGrid(loadLabelMap(ls.path, o), scan));
    if (notes) {
        *notes += ls.path + ": " + std::to_string(m->entries.size() - 1) + " labels\n";
        for (const auto& n : m->notes) *notes += n + "\n";
    }
    return m;
}

ContentBox visibleContent(const Volume& v, const ColorRamp& tf) {
    const glm::ivec3 d = v.dims();
    // A voxel counts when the baked table (as the renderers read it) is non-zero at its value
    // or at a neighbouring entry.
    constexpr int kSize = 1024;
    const std::vector<float> lut = tf.bake(kSize);
    std::vector<char> visible(kSize, 0);
    for (int i = 0; i < kSize; ++i)
        for (int j = std::max(0, i - 1); j <= std::min(kSize - 1, i + 1); ++j)
            if (lut[std::size_t(j) * 4 + 3] > 0.0f) visible[i] = 1;
    glm::ivec3 lo(INT32_MAX), hi(-1);
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j) {
            int first = -1, last = -1;
            for (int i = 0; i < d.x; ++i) {
                const int b = int(std::lround(v.normalizedAt(i, j, k) * (kSize - 1)));
                if (!visible[std::clamp(b, 0, kSize - 1)]) continue;
                if (first < 0) first = i;
                last = i;
            }
            if (first < 0) continue;
            lo = glm::min(lo, glm::ivec3(first, j, k));
            hi = glm::max(hi, glm::ivec3(last, j, k));
        }
    const glm::dvec3 ext = v.extent(), sp = v.spacing();
    ContentBox box;
    if (hi.x < 0) {
        box.lo = -0.5 * ext;
        box.hi = 0.5 * ext;
        return box;
    }
    box.lo = glm::max(-0.5 * ext, glm::dvec3(lo - 1) * sp - 0.5 * ext);
    box.hi = glm::min(0.5 * ext, glm::dvec3(hi + 2) * sp - 0.5 * ext);
    return box;
}

void frameVisibleContent(Scene& s, const Volume& v) {
    ContentBox b = visibleContent(v, s.transferFunction);
    // Only what the crop box keeps.
    const glm::dvec3 ext = v.extent();
    const glm::dvec3 lo = (s.clipping.cropLo - 0.5) * ext, hi = (s.clipping.cropHi - 0.5) * ext;
    const glm::dvec3 nlo = glm::max(b.lo, lo), nhi = glm::min(b.hi, hi);
    if (nlo.x < nhi.x && nlo.y < nhi.y && nlo.z < nhi.z) {
        b.lo = nlo;
        b.hi = nhi;
    } else {
        b.lo = lo;
        b.hi = hi;
    }
    s.camera.fitBox(b.lo, b.hi, sceneAxes(s, v));
}

void completeScene(Scene& s, const ReadReport& given, const Volume& v) {
    if (!given.hasTransferFunction) {
        s.transferFunction = defaultTransferFunction(v);
        s.transferFunctionImport = {};  // an import was for the scene's own volume
    }
    if (!given.hasRotation) {
        StandardView sv = StandardView::Anterior;
        if (!given.standardView.empty()) parseStandardView(given.standardView, sv);
        const Projection p = s.camera.projection;
        const Camera keep = s.camera;
        s.camera.setStandardView(sv, v.extent(), sceneAxes(s, v));
        s.camera.projection = p;
        if (given.hasCameraSize) {
            s.camera.distance = keep.distance;
            s.camera.orthoHeight = keep.orthoHeight;
            s.camera.target = keep.target;
        } else {
            frameVisibleContent(s, v);
        }
    } else if (!given.hasCameraSize) {
        frameVisibleContent(s, v);
    }
}

PreviewFrame previewFrame(const Scene& scene, int viewWidth, int viewHeight, int divisor) {
    divisor = std::max(1, divisor);
    PreviewFrame p;
    p.scene = scene;
    p.width = std::max(16, viewWidth / divisor);
    p.height = std::max(16, viewHeight / divisor);
    p.scene.render.sampleDistance = std::max(scene.render.sampleDistance, kPreviewSampleDistance);
    // One seed sample a slice: the sub-samples that keep thin contours from striping a figure
    // cost half the preview's slab work, and at the preview's coarse steps they cannot hide
    // its sampling anyway.
    p.scene.render.seedSubsteps = 1;
    // No surface sub-samples: the rings they remove are finer than the preview's pixels.
    p.scene.render.surfaceSubsamples = 1;
    // Generations paced by depth: the preview's slices are coarser by the factor its sample
    // distance grew, and its generations fewer by as much, so it keeps the frame's slices per
    // generation (as with M) and the cost it had with M (the look is invariant in M).
    if (scene.haloSettings.generations > 0) {
        const double f = scene.render.sampleDistance / p.scene.render.sampleDistance;
        p.scene.haloSettings.generations = std::max(1, int(std::lround(scene.haloSettings.generations * f)));
    }
    if (scene.haloSettings.referenceSize == 0) {
        const int fewer = int(std::lround(std::log2(double(divisor))));
        p.scene.haloSettings.spreadingPasses = std::max(0, scene.haloSettings.spreadingPasses - fewer);
    }
    return p;
}

} // namespace halo
