// Cutaways: a crop box and clip planes narrow every ray's segment (FrameSetup::sliceRange), so
// GL, the CPU reference and picking agree; scene files keep and validate them.
#include <gtest/gtest.h>

#include "TestUtil.h"
#include "halo/Error.h"
#include "halo/Picking.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"

using namespace halo;

namespace {

Scene clippedScene(const Volume& v, int w, int h) {
    Scene s = test::sceneFor(v, w, h);
    s.clipping.cropLo = {0.1, 0.0, 0.2};
    s.clipping.cropHi = {0.95, 0.8, 1.0};
    ClipPlane front;  // cut away the front (anterior, -y) third
    front.point = {0, -0.15 * v.extent().y, 0};
    front.normal = glm::normalize(glm::dvec3(0.2, -1, 0.1));
    s.clipping.planes.push_back(front);
    ClipPlane off = front;
    off.enabled = false;
    off.normal = {1, 0, 0};
    off.point = {0, 0, 0};
    s.clipping.planes.push_back(off);  // disabled: no effect
    return s;
}

double coverage(const Image& img) {
    double a = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) a += img.at(x, y)[3];
    return a / (img.width * img.height);
}

} // namespace

TEST(Clipping, GlMatchesCpuWithCropAndPlanes) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    for (bool perspective : {false, true}) {
        Scene s = clippedScene(*v, 64, 56);
        if (perspective) s.camera.projection = Projection::Perspective;
        const auto c = test::compareGlCpu(v, s, perspective ? "clipping_persp" : "clipping_ortho", 1.0 / 255.0, 0.08);
        EXPECT_LE(c.diff.rmse, 1.0 / 255.0) << c.where;
        EXPECT_LE(c.diff.maxAbs, 0.08) << c.where;
    }
}

TEST(Clipping, GlMatchesCpuWithHalosAndACut) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    Scene s = clippedScene(*v, 64, 64);
    applyPreset(s, builtinPreset("dark-depth-halo"));
    const auto c = test::compareGlCpu(v, s, "clipping_halos", 1.0 / 255.0, 0.05);
    EXPECT_LE(c.diff.rmse, 1.0 / 255.0) << c.where;
    EXPECT_LE(c.diff.maxAbs, 0.05) << c.where;
}

TEST(Clipping, CutsRemoveWhatTheyCut) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    Scene full = test::sceneFor(*v, 64, 64);
    full.render.transparentBackground = true;
    Scene cropped = full;
    cropped.clipping.cropHi = {0.5, 1, 1};  // keep the half at low i only
    Scene everything = full;
    ClipPlane all;
    all.normal = {0, 0, 1};
    all.point = {0, 0, -1e4};  // removes everything above a plane far below the box
    everything.clipping.planes.push_back(all);
    test::renderer().setVolume(v);
    auto render = [&](const Scene& s) {
        test::renderer().render(s, 64, 64);
        return test::renderer().readImage();
    };
    const double cf = coverage(render(full)), cc = coverage(render(cropped)), ce = coverage(render(everything));
    EXPECT_GT(cf, 0.2);
    EXPECT_LT(cc, 0.8 * cf);
    EXPECT_GT(cc, 0.2 * cf);
    EXPECT_EQ(ce, 0.0);
}

TEST(Clipping, PickingSeesOnlyWhatIsKept) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    Scene s = test::sceneFor(*v, 64, 64);  // anterior view: rays run towards +y
    const auto hit = pickFirstHit(*v, s, 32, 32, 64, 64);
    ASSERT_TRUE(hit);
    // Cuts removing what lies in front of a depth (the ray runs towards +y): what is picked lies
    // behind the cut, or nothing is.
    for (double offset : {-20.0, -5.0, 10.0}) {
        Scene t = s;
        ClipPlane cut;
        cut.point = *hit + glm::dvec3(0, offset, 0);
        cut.normal = {0, -1, 0};
        t.clipping.planes.push_back(cut);
        const auto after = pickFirstHit(*v, t, 32, 32, 64, 64);
        if (after) EXPECT_GE(after->y, cut.point.y - 1e-6) << offset;
        if (offset > 0) EXPECT_FALSE(after && after->y < hit->y) << offset;
    }
}

TEST(Clipping, SceneFilesKeepAndValidateIt) {
    Scene s;
    s.clipping.cropLo = {0.1, 0.2, 0.3};
    s.clipping.cropHi = {0.9, 0.8, 0.7};
    ClipPlane p;
    p.point = {1, 2, 3};
    p.normal = glm::normalize(glm::dvec3(1, 1, 0));
    p.enabled = false;
    s.clipping.planes.push_back(p);
    const Scene back = sceneFromJson(sceneToJson(s), "mem");
    EXPECT_EQ(back.clipping.cropLo, s.clipping.cropLo);
    EXPECT_EQ(back.clipping.cropHi, s.clipping.cropHi);
    ASSERT_EQ(back.clipping.planes.size(), 1u);
    EXPECT_EQ(back.clipping.planes[0].enabled, false);
    EXPECT_NEAR(glm::length(back.clipping.planes[0].normal - p.normal), 0, 1e-12);
    const char* bad[][2] = {
        {R"({"crop": {"lo": [0.5, 0, 0], "hi": [0.4, 1, 1]}})", "$.clipping.crop"},
        {R"({"crop": {"lo": [0, 0, -0.1]}})", "$.clipping.crop.lo[2]"},
        {R"({"planes": [{"point": [0, 0, 0]}]})", "$.clipping.planes[0].normal"},
        {R"({"planes": [{"normal": [0, 0, 0]}]})", "$.clipping.planes[0].normal"},
        {R"({"planes": [{"normal": [0,0,1]},{"normal": [0,0,1]},{"normal": [0,0,1]},{"normal": [0,0,1]},{"normal": [0,0,1]},{"normal": [0,0,1]},{"normal": [0,0,1]}]})", "$.clipping.planes"},
    };
    for (const auto& b : bad) {
        const std::string text = std::string(R"({"format": "halo-studio-scene", "version": 2, "clipping": )") + b[0] + "}";
        try {
            sceneFromJson(text, "cut.json");
            ADD_FAILURE() << "accepted " << b[0];
        } catch (const InputError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("cut.json"), std::string::npos) << m;
            EXPECT_NE(m.find(b[1]), std::string::npos) << m;
        }
    }
}
