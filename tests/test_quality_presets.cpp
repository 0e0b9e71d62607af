// The studio's Draft and Final quality (halo/QualityPresets.h) against the converged render, as
// `halo-bench error --recommend` measured them: the CT head (oriented LPI, anterior view as the
// bench frames it), 256^2, white-contour and dark-depth-halo. Metric: the stripe measure
// (halo/Image.h, 1/255) of Final against the converged render (M = 1, ds 0.125), within
// QualityBounds' final factor (1.25) of the floor plus 1/255 of quantisation slack, and its RMSE
// within 1.25x of the RMSE floor. The floor (bench/ErrorReport.h) is the scene default's no-halo
// pair (ds 0.5, four surface sub-samples, halos off, against the converged render with them
// off; measured 0.71/255), its RMSE at least 1/255. Measured (bench, 2026-12-24): white-contour
// stripe 1.53 (bound 1.89), RMSE 0.0016; dark-depth-halo 0.74, 0.0011.
// Draft costs less work than Final: fewer slices and fewer generations (FrameStats, counted, not
// timed).
#include "TestUtil.h"

#include "halo/QualityPresets.h"
#include "halo/SceneIO.h"

using namespace halo;

namespace {

constexpr double kFinalFactor = 1.25;  // bench/ErrorReport.h, QualityBounds::kFinal
constexpr double kStripeSlack = 1.0;   // 1/255, QualityBounds::kStripeSlack
constexpr double kMinRmseFloor = 1.0 / 255.0;  // QualityBounds::kMinRmseFloor

// The bench's view (bench/Common.cpp, baseScene): anterior, orthographic, framed by the bounding
// sphere, at the template's own halo widths (referenceSize 512, as a scene gets it).
Scene benchScene(const Volume& v, const std::string& preset) {
    Scene s = defaultScene(v);
    s.width = s.height = 256;
    s.volume.orientation = "LPI";
    s.camera.projection = Projection::Orthographic;
    s.camera.setStandardView(StandardView::Anterior, v.extent(), sceneAxes(s, v));
    const double diameter = glm::length(v.extent());
    s.camera.target = glm::dvec3(0);
    s.camera.orthoHeight = diameter * 1.02;
    s.camera.distance = diameter;
    applyPreset(s, builtinPreset(preset));
    return s;
}

struct Frame {
    Image image;
    FrameStats stats;
};

Frame render(const std::shared_ptr<Volume>& v, const Scene& s) {
    Renderer& r = test::renderer();
    if (r.volume() != v.get()) r.setVolume(v);
    Frame f;
    f.stats = r.render(s, s.width, s.height);
    f.image = r.readImage();
    return f;
}

// The converged render of a scene: M = 1 at ds 0.125, the field at full resolution.
Scene converged(Scene s) {
    s.haloSettings.slicesPerGeneration = 1;
    s.render.sampleDistance = 0.125;
    s.haloSettings.halfResolution = false;
    return s;
}

Scene withoutHalos(Scene s) {
    s.halos.clear();
    return s;
}

} // namespace

TEST(QualityPresets, DraftAndFinalAreNamedAndMatch) {
    ASSERT_EQ(qualityPresets().size(), 2u);
    const QualityPreset* draft = findQualityPreset("draft");
    const QualityPreset* fin = findQualityPreset("final");
    ASSERT_TRUE(draft && fin);
    Scene s;
    EXPECT_EQ(matchingQuality(s), nullptr) << "a new scene is the scene default, neither preset";
    applyQuality(s, *fin);
    EXPECT_EQ(matchingQuality(s), fin);
    applyQuality(s, *draft);
    EXPECT_EQ(matchingQuality(s), draft);
    s.render.sampleDistance *= 0.5;
    EXPECT_EQ(matchingQuality(s), nullptr);
}

TEST(QualityPresets, CtHeadFinalWithinTheFloorAndDraftCheaper) {
    auto v = test::sharedScan("cthead_unc/CThead.nhdr", 1);
    if (!v) GTEST_SKIP() << "no " << test::sharedData("cthead_unc/CThead.nhdr") << " (../shared/data absent)";
    const QualityPreset& fin = *findQualityPreset("final");
    const QualityPreset& draft = *findQualityPreset("draft");
    // The floor: the scene default and the converged render, both without halos (the same for
    // both templates: neither changes the shading).
    const Scene plainDefault = withoutHalos(benchScene(*v, "white-contour"));
    const ImageDifference floor =
        compareImages(render(v, plainDefault).image, render(v, converged(plainDefault)).image);
    const double rmseFloor = std::max(floor.rmse, kMinRmseFloor);
    for (const char* preset : {"white-contour", "dark-depth-halo"}) {
        Scene s = benchScene(*v, preset), f = s, d = s;
        ASSERT_EQ(s.render.shading, plainDefault.render.shading);
        applyQuality(f, fin);
        applyQuality(d, draft);
        const Frame fFrame = render(v, f), dFrame = render(v, d);
        const Image conv = render(v, converged(f)).image;
        const ImageDifference e = compareImages(fFrame.image, conv);
        std::printf("[metric] cthead %s final: stripe %.2f/255 (no-halo floor %.2f, bound %.2f), RMSE %.5f (floor "
                    "%.5f, bound %.5f); work: final %d slices %d generations, draft %d slices %d generations\n",
                    preset, e.stripe, floor.stripe, kFinalFactor * floor.stripe + kStripeSlack, e.rmse, rmseFloor,
                    kFinalFactor * rmseFloor, fFrame.stats.slices, fFrame.stats.generations, dFrame.stats.slices,
                    dFrame.stats.generations);
        const std::string dir = test::outputDir(std::string("quality_cthead_") + preset);
        writeImage(dir + "/final.png", fFrame.image);
        writeImage(dir + "/draft.png", dFrame.image);
        writeImage(dir + "/converged.png", conv);
        EXPECT_LE(e.stripe, kFinalFactor * floor.stripe + kStripeSlack) << preset << ": images in " << dir;
        EXPECT_LE(e.rmse, kFinalFactor * rmseFloor) << preset << ": images in " << dir;
        EXPECT_LT(dFrame.stats.slices, fFrame.stats.slices) << preset;
        EXPECT_LT(dFrame.stats.generations, fFrame.stats.generations) << preset;
    }
}
