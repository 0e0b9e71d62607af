// Framing: the default camera frames the visible content (its bounding sphere) at every standard
// view and aspect, and orbiting never moves any of it out of the picture. The camera's size
// spans the image's shorter side, so a portrait view shows what a square one does.
#include <gtest/gtest.h>

#include <cmath>

#include "TestUtil.h"
#include "halo/DemoVolume.h"
#include "halo/Picking.h"
#include "halo/SceneSetup.h"

using namespace halo;

namespace {

// Fraction of the image by which the content's box corners stay inside it (negative: outside).
double worstInset(const Scene& s, const Volume& v, const ContentBox& b, int w, int h) {
    double worst = 1e9;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 local((c & 1 ? b.hi.x : b.lo.x), (c & 2 ? b.hi.y : b.lo.y), (c & 4 ? b.hi.z : b.lo.z));
        const glm::dvec3 p = projectToView(s, v, v.displayAxes() * local, w, h);
        worst = std::min({worst, p.x / w, p.y / h, 1.0 - p.x / w, 1.0 - p.y / h});
    }
    return worst;
}

} // namespace

TEST(Framing, ContentStaysInThePictureAtEveryViewAspectAndOrbit) {
    auto demo = std::make_shared<Volume>(makeDemoVolume(64));
    auto turned = std::make_shared<Volume>(test::makeBlobFloat(glm::ivec3(40, 30, 24), glm::dvec3(1.0, 1.5, 2.0)));
    turned->setDirection(glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1), glm::dvec3(-1, 0, 0)));
    for (const auto& v : {demo, turned}) {
        Scene s = defaultScene(*v);
        const ContentBox box = visibleContent(*v, s.transferFunction);
        for (Projection proj : {Projection::Orthographic, Projection::Perspective}) {
            for (int sv = 0; sv < 6; ++sv) {
                s.camera.projection = proj;
                s.camera.setStandardView(StandardView(sv), v->extent(), v->displayAxes());
                frameVisibleContent(s, *v);
                const Camera framed = s.camera;
                for (auto [w, h] : {std::pair{512, 512}, std::pair{600, 800}, std::pair{2048, 1536}, std::pair{300, 1200}}) {
                    for (int orbit = 0; orbit < 12; ++orbit) {
                        s.camera = framed;
                        s.camera.orbit(orbit * 37.0, orbit * 23.0 - 120.0);
                        const double inset = worstInset(s, *v, box, w, h);
                        EXPECT_GT(inset, 0.0) << "view " << sv << " " << w << "x" << h << " orbit " << orbit
                                              << (proj == Projection::Perspective ? " perspective" : " orthographic");
                    }
                }
            }
        }
    }
}

TEST(Framing, VisibleContentIsTheTransferFunctionsPart) {
    // A bright cube in a dark volume: the content box is the cube's, grown by a voxel.
    Volume v(glm::ivec3(32, 32, 32), VoxelType::UInt8, glm::dvec3(1.0));
    for (int k = 10; k < 20; ++k)
        for (int j = 4; j < 12; ++j)
            for (int i = 20; i < 30; ++i) v.setValue(i, j, k, 200);
    v.updateStatistics();
    ColorRamp tf({{0.0, {1, 1, 1, 0}}, {0.5, {1, 1, 1, 0}}, {0.6, {1, 1, 1, 0.5}}, {1.0, {1, 1, 1, 1}}});
    const ContentBox b = visibleContent(v, tf);
    EXPECT_NEAR(b.lo.x, 19 - 16, 1e-9);
    EXPECT_NEAR(b.hi.x, 31 - 16, 1e-9);
    EXPECT_NEAR(b.lo.y, 3 - 16, 1e-9);
    EXPECT_NEAR(b.hi.y, 13 - 16, 1e-9);
    EXPECT_NEAR(b.lo.z, 9 - 16, 1e-9);
    EXPECT_NEAR(b.hi.z, 21 - 16, 1e-9);
    // Nothing visible: the whole box.
    const ContentBox none = visibleContent(v, ColorRamp({{0.0, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 0}}}));
    EXPECT_EQ(none.lo, glm::dvec3(-16));
    EXPECT_EQ(none.hi, glm::dvec3(16));
}

TEST(Framing, PortraitShowsWhatTheSquareShows) {
    // The camera spans the shorter side: the centre row of a square frame and the centre row
    // of a portrait frame of the same width see the same points.
    auto v = std::make_shared<Volume>(makeDemoVolume(32));
    Scene s = defaultScene(*v);
    frameVisibleContent(s, *v);
    for (Projection proj : {Projection::Orthographic, Projection::Perspective}) {
        s.camera.projection = proj;
        const glm::dvec3 p(30, -20, 10);
        const glm::dvec3 sq = projectToView(s, *v, p, 400, 400);
        const glm::dvec3 tall = projectToView(s, *v, p, 400, 800);
        EXPECT_NEAR(sq.x, tall.x, 1e-6);
        EXPECT_NEAR(sq.y + 200, tall.y, 1e-6);
    }
}
