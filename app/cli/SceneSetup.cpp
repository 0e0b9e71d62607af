#include "SceneSetup.h"

#include "halo/DemoVolume.h"
#include "halo/VolumeIO.h"

namespace halo {

std::shared_ptr<Volume> loadSceneVolume(const VolumeSource& src, const std::function<bool(double)>& progress,
                                        std::string* notes, const LoadOptions& options) {
    if (src.path.empty()) return std::make_shared<Volume>(makeDemoVolume(src.demoSize));
    LoadOptions opt = options;
    opt.progress = progress;
    VolumeInfo info;
    auto v = std::make_shared<Volume>(loadVolume(src.path, opt, &info));
    if (notes)
        for (const auto& n : info.notes) *notes += n + "\n";
    return v;
}

void completeScene(Scene& s, const ReadReport& given, const Volume& v) {
    if (!given.hasTransferFunction) s.transferFunction = defaultTransferFunction(v);
    const double aspect = double(s.width) / double(s.height);
    if (!given.hasRotation) {
        StandardView sv = StandardView::Anterior;
        if (!given.standardView.empty()) parseStandardView(given.standardView, sv);
        const Projection p = s.camera.projection;
        const Camera keep = s.camera;
        s.camera.setStandardView(sv, v.extent(), v.displayAxes());
        s.camera.projection = p;
        if (given.hasCameraSize) {
            s.camera.distance = keep.distance;
            s.camera.orthoHeight = keep.orthoHeight;
        } else {
            s.camera.fit(v.extent(), aspect, v.displayAxes());
        }
        s.camera.target = keep.target;
    } else if (!given.hasCameraSize) {
        const glm::dvec3 t = s.camera.target;
        s.camera.fit(v.extent(), aspect, v.displayAxes());
        s.camera.target = t;
    }
}

} // namespace halo
