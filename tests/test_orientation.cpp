// Orientation you can fix: a scene's orientation code replaces the file's direction matrix, in
// the GL renderer, the CPU reference, picking and framing alike; scene files keep and validate it.
#include <gtest/gtest.h>

#include <filesystem>

#include "TestUtil.h"
#include "halo/Error.h"
#include "halo/Picking.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"

using namespace halo;

namespace {

Image flipVertically(const Image& a) {
    Image b(a.width, a.height);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 4; ++c) b.at(x, y)[c] = a.at(x, a.height - 1 - y)[c];
    return b;
}

} // namespace

TEST(Orientation, Codes) {
    glm::dmat3 m;
    ASSERT_TRUE(parseOrientation("LPS", m));
    EXPECT_EQ(m, glm::dmat3(1.0));
    ASSERT_TRUE(parseOrientation("lpi", m));
    EXPECT_EQ(m[2], glm::dvec3(0, 0, -1));
    ASSERT_TRUE(parseOrientation("AIR", m));
    EXPECT_EQ(m[0], glm::dvec3(0, -1, 0));
    EXPECT_EQ(m[1], glm::dvec3(0, 0, -1));
    EXPECT_EQ(m[2], glm::dvec3(-1, 0, 0));
    for (const char* bad : {"", "LP", "LPSS", "LLS", "LRS", "XYZ", "PSP"}) EXPECT_FALSE(parseOrientation(bad, m)) << bad;
}

TEST(Orientation, SceneFileKeepsAndValidatesIt) {
    Scene s;
    s.volume.orientation = "LPI";
    const Scene back = sceneFromJson(sceneToJson(s), "mem");
    EXPECT_EQ(back.volume.orientation, "LPI");
    try {
        sceneFromJson(R"({"format": "halo-studio-scene", "version": 2, "volume": {"builtin": "demo", "orientation": "LPX"}})", "o.json");
        FAIL() << "accepted a bad orientation";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("o.json"), std::string::npos) << m;
        EXPECT_NE(m.find("$.volume.orientation"), std::string::npos) << m;
    }
}

TEST(Orientation, GlMatchesCpuWithAnOrientationSet) {
    auto v = std::make_shared<Volume>(test::makeSpheres(glm::ivec3(40, 36, 30), glm::dvec3(1, 1, 1.5)));
    for (const char* code : {"RAI", "SLA"}) {
        Scene s = test::sceneFor(*v, 64, 56);
        s.volume.orientation = code;
        s.camera.setStandardView(StandardView::Left, v->extent(), sceneAxes(s, *v));
        frameVisibleContent(s, *v);
        const auto c = test::compareGlCpu(v, s, std::string("orientation_") + code, 1.0 / 255.0, 0.08);
        EXPECT_LE(c.diff.rmse, 1.0 / 255.0) << code << " " << c.where;
        EXPECT_LE(c.diff.maxAbs, 0.08) << code << " " << c.where;
    }
}

TEST(Orientation, FlippingHeadFootMirrorsTheAnteriorView) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    Scene s = test::sceneFor(*v, 64, 64);
    s.render.shading = false;  // a light from above would not mirror
    auto render = [&](const std::string& code) {
        Scene t = s;
        t.volume.orientation = code;
        t.camera.setStandardView(StandardView::Anterior, v->extent(), sceneAxes(t, *v));
        frameVisibleContent(t, *v);
        test::renderer().setVolume(v);
        test::renderer().render(t, 64, 64);
        return test::renderer().readImage();
    };
    const Image up = render("LPS"), down = render("LPI");
    const ImageDifference same = compareImages(up, flipVertically(down));
    const ImageDifference differ = compareImages(up, down);
    EXPECT_LT(same.rmse, 0.01) << "measured " << same.rmse;
    EXPECT_GT(differ.rmse, 0.02);  // the head is not symmetric top to bottom (measured 0.047)
}

TEST(Orientation, CtHeadSlicesHeadToToeShowUpright) {
    const auto scan = test::sharedScan("cthead_unc/CThead.nhdr", 4);
    if (!scan) GTEST_SKIP() << "no " << test::sharedData("cthead_unc/CThead.nhdr") << " (../shared/data absent)";
    const Volume& v = *scan;
    // The file carries no orientation, and its first slice is the top of the head.
    Scene s = defaultScene(v);
    s.volume.orientation = "LPI";
    s.camera.setStandardView(StandardView::Anterior, v.extent(), sceneAxes(s, v));
    frameVisibleContent(s, v);
    const glm::dvec3 ext = v.extent();
    const glm::dmat3 axes = sceneAxes(s, v);
    const glm::dvec3 first = axes * glm::dvec3(0, 0, -0.5 * ext.z), last = axes * glm::dvec3(0, 0, 0.5 * ext.z);
    EXPECT_GT(projectToView(s, v, first, 100, 100).y, projectToView(s, v, last, 100, 100).y)
        << "the first slice (the top of the head) is not at the top of the anterior view";
    // Without the fix it is the other way up.
    Scene raw = defaultScene(v);
    raw.camera.setStandardView(StandardView::Anterior, v.extent(), sceneAxes(raw, v));
    EXPECT_LT(projectToView(raw, v, v.displayAxes() * glm::dvec3(0, 0, -0.5 * ext.z), 100, 100).y,
              projectToView(raw, v, v.displayAxes() * glm::dvec3(0, 0, 0.5 * ext.z), 100, 100).y);
}
