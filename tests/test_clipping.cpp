// Cutaways: a crop box and clip planes narrow every ray's segment (FrameSetup::sliceRange), so
// GL, the CPU reference and picking agree; scene files keep and validate them.
#include <gtest/gtest.h>

#include <cmath>

#include "TestUtil.h"
#include "halo/CutHandles.h"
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

namespace {
// GL against the CPU reference on the clipped scene with a template's halos.
void expectHalosMatchWithCuts(const char* preset, bool cutFaceHalos, const char* name) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    Scene s = clippedScene(*v, 64, 64);
    test::applyTemplate(s, preset);
    s.clipping.cutFaceHalos = cutFaceHalos;
    const auto c = test::compareGlCpu(v, s, name, 1.0 / 255.0, 0.05);
    EXPECT_LE(c.diff.rmse, 1.0 / 255.0) << c.where;
    EXPECT_LE(c.diff.maxAbs, 0.05) << c.where;
}
} // namespace

TEST(Clipping, GlMatchesCpuWithHalosAndACut) { expectHalosMatchWithCuts("dark-depth-halo", false, "clipping_halos"); }

TEST(Clipping, GlMatchesCpuWithCutFacesEmittingHalos) {
    expectHalosMatchWithCuts("cyan-glow", true, "clipping_cut_face_halos");
}

namespace {
// A rod along k through the whole box, seen from the front with room above and below the box:
// the box's top and bottom faces cut it.
Volume rod() {
    Volume v({40, 40, 40}, VoxelType::UInt8, {1, 1, 1});
    for (int k = 0; k < 40; ++k)
        for (int j = 0; j < 40; ++j)
            for (int i = 0; i < 40; ++i) {
                const double r = std::hypot(i + 0.5 - 20, j + 0.5 - 20);
                v.setValue(i, j, k, std::clamp((7.0 - r) * 80.0, 0.0, 200.0));
            }
    v.updateStatistics();
    return v;
}

// The halo's mean opacity contribution (halo image minus the image without halos, luminance
// difference) over rows [y0, y1) and columns [x0, x1).
double haloIn(const Image& with, const Image& without, int x0, int x1, int y0, int y1) {
    double sum = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c) sum += std::fabs(with.at(x, y)[c] - without.at(x, y)[c]);
    return sum / (3.0 * (x1 - x0) * (y1 - y0));
}
} // namespace

// What the volume's box cuts seeds no halo along the cut unless the scene asks for it; the
// rod's own silhouette keeps its halo. Metric: the mean colour difference the halo makes in a
// band of rows just below the box (where the rod's cut end is) and beside the rod's middle.
TEST(Clipping, BoxFacesSeedNoHaloUnlessAsked) {
    auto v = std::make_shared<Volume>(rod());
    Scene s = defaultScene(*v);
    s.width = s.height = 96;
    s.camera.setStandardView(StandardView::Anterior, v->extent());
    s.camera.target = glm::dvec3(0);
    s.camera.orthoHeight = 1.8 * v->extent().z;
    test::applyTemplate(s, "cyan-glow");
    Renderer& r = test::renderer();
    r.setVolume(v);
    Scene plain = s;
    plain.halos.clear();
    r.render(plain, 96, 96);
    const Image none = r.readImage();
    r.render(s, 96, 96);
    const Image faded = r.readImage();
    s.clipping.cutFaceHalos = true;
    r.render(s, 96, 96);
    const Image cut = r.readImage();
    // The box spans rows 48 +- 96/1.8/2 = [21, 75); its bottom face is at row 21 (bottom-up).
    const double belowFaded = haloIn(faded, none, 36, 60, 12, 20), belowCut = haloIn(cut, none, 36, 60, 12, 20);
    const double sideFaded = haloIn(faded, none, 20, 38, 40, 56), sideCut = haloIn(cut, none, 20, 38, 40, 56);
    std::printf("[metric] halo below the box: %.4f faded, %.4f with cut-face halos; beside the rod: %.4f, %.4f\n",
                belowFaded, belowCut, sideFaded, sideCut);
    writeImage(test::outputDir("clipping") + "/rod_faded.png", faded);
    writeImage(test::outputDir("clipping") + "/rod_cut_face_halos.png", cut);
    EXPECT_GT(belowCut, 0.02) << "a cut face that is asked to emit shows a halo";
    EXPECT_LT(belowFaded, 0.2 * belowCut) << "the box's face drew a halo";
    EXPECT_GT(sideFaded, 0.5 * sideCut) << "the rod's silhouette lost its halo";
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
        if (after) {
            EXPECT_GE(after->y, cut.point.y - 1e-6) << offset;
        }
        if (offset > 0) {
            EXPECT_FALSE(after && after->y < hit->y) << offset;
        }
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

// The Cut tool's handles (CutHandles.h): a drag along a face's screen direction moves that face
// by the dragged millimetres, a drag across it does nothing, and a plane moves along its normal.
TEST(Clipping, CutHandlesMoveFacesAndPlanesByTheDraggedDistance) {
    auto v = std::make_shared<Volume>(makeDemoVolume(32));
    Scene s = test::sceneFor(*v, 200, 160);
    s.camera.orbit(25, 15);
    s.clipping.cropLo = glm::dvec3(0.2);
    s.clipping.cropHi = glm::dvec3(0.8);
    s.clipping.planes.push_back({{0, 0, 0}, {0, 0, 1}, true});
    s.clipping.planes.push_back({{0, 0, 0}, {1, 0, 0}, false});  // disabled: no handle
    const auto handles = cutHandles(s, *v, 200, 160);
    ASSERT_EQ(handles.size(), 7u);
    EXPECT_EQ(cropBoxEdges(s, *v, 200, 160).size(), 12u);
    for (const CutHandle& h : handles) {
        EXPECT_GT(glm::length(h.pxPerMm), 0.0);
        EXPECT_EQ(nearestCutHandle(handles, h.screen + glm::dvec2(2, 1), 12.0) >= 0, true);
    }
    const glm::dvec3 ext = v->extent();
    for (int face = 0; face < 6; ++face) {
        const CutHandle& h = handles[std::size_t(face)];
        Scene t = s;
        dragCutHandle(t, *v, h, h.pxPerMm * 3.0);  // 3 mm outwards
        const int a = face / 2;
        const double moved = face % 2 ? t.clipping.cropHi[a] - 0.8 : 0.2 - t.clipping.cropLo[a];
        EXPECT_NEAR(moved * ext[a], 3.0, 1e-9) << "face " << face;
        Scene u = s;
        dragCutHandle(u, *v, h, glm::dvec2(-h.pxPerMm.y, h.pxPerMm.x) * 3.0);  // across: no move
        EXPECT_NEAR(glm::length(u.clipping.cropHi - s.clipping.cropHi) + glm::length(u.clipping.cropLo - s.clipping.cropLo),
                    0.0, 1e-9);
        // The handle follows: after the drag it lies further along its screen direction.
        const CutHandle after = cutHandles(t, *v, 200, 160)[std::size_t(face)];
        if (glm::length(h.pxPerMm) > 0.3) {
            EXPECT_GT(glm::dot(after.screen - h.screen, h.pxPerMm), 0.0) << face;
        }
    }
    // A face never passes its opposite nor leaves the box.
    Scene t = s;
    dragCutHandle(t, *v, handles[1], -handles[1].pxPerMm * 1e4);
    EXPECT_NEAR(t.clipping.cropHi.x, t.clipping.cropLo.x + 0.01, 1e-12);
    dragCutHandle(t, *v, handles[0], handles[0].pxPerMm * 1e4);
    EXPECT_EQ(t.clipping.cropLo.x, 0.0);
    // The plane: 4 mm along its normal.
    const CutHandle& ph = handles[6];
    EXPECT_EQ(ph.kind, CutHandle::Kind::Plane);
    dragCutHandle(t, *v, ph, ph.pxPerMm * 4.0);
    EXPECT_NEAR(t.clipping.planes[0].point.z, 4.0, 1e-9);
}
