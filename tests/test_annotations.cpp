// Annotations for print: the scale bar is as long as the camera makes that many millimetres (found
// by projecting two points through the view, not from the layout's own arithmetic), the letters
// name the patient directions of the view, and every output (flat, bands, layer) draws the same.
#include <gtest/gtest.h>

#include <cmath>

#include "TestUtil.h"
#include "halo/AnnotatedRender.h"
#include "halo/Annotations.h"
#include "halo/DemoVolume.h"
#include "halo/Error.h"
#include "halo/Layers.h"
#include "halo/Picking.h"
#include "halo/SceneSetup.h"

using namespace halo;

namespace {

Scene demoScene(const Volume& v, int w, int h) {
    Scene s = defaultScene(v);
    s.width = w;
    s.height = h;
    s.camera.setStandardView(StandardView::Anterior, v.extent(), v.displayAxes());
    return s;
}

// The bar's length as drawn: the ink's coverage summed along the middle row of the bar's rectangle
// (anti-aliased ends count by their coverage), over a white figure.
double drawnBarLength(const Image& img, const AnnotationLayout& l) {
    const int row = int(std::floor((l.barLo.y + l.barHi.y) / 2));
    double sum = 0;
    for (int x = 0; x < img.width; ++x) sum += img.at(x, img.height - 1 - row)[3];
    return sum;
}

// The distance in pixels that `mm` millimetres along the camera's right make at the target's depth.
double projectedPixels(const Scene& s, const Volume& v, double mm) {
    const glm::dvec3 right = glm::mat3_cast(s.camera.rotation)[0];
    const glm::dvec3 a = projectToView(s, v, s.camera.target, s.width, s.height);
    const glm::dvec3 b = projectToView(s, v, s.camera.target + right * mm, s.width, s.height);
    return glm::length(glm::dvec2(b - a));
}

} // namespace

TEST(Annotations, ScaleBarIsItsLengthInMillimetresWithinOnePixel) {
    const Volume v = makeDemoVolume(48);
    for (Projection proj : {Projection::Orthographic, Projection::Perspective})
        for (auto [w, h] : {std::pair{640, 480}, std::pair{300, 700}, std::pair{2008, 1506}}) {
            Scene s = demoScene(v, w, h);
            s.camera.projection = proj;
            s.annotations.scaleBarMm = 50;
            const AnnotationLayout l = layoutAnnotations(s, w, h, {});
            ASSERT_TRUE(l.scaleBar);
            Image layer = annotationLayer(l);
            const double drawn = drawnBarLength(layer, l), expected = projectedPixels(s, v, 50);
            EXPECT_NEAR(drawn, expected, 1.0) << w << "x" << h << (proj == Projection::Perspective ? " perspective" : "");
            EXPECT_EQ(l.barLabel.text.find("at the focus depth") != std::string::npos, proj == Projection::Perspective);
        }
}

TEST(Annotations, ScaleBarThatCannotFitIsRefused) {
    const Volume v = makeDemoVolume(48);
    Scene s = demoScene(v, 400, 300);
    s.annotations.scaleBarMm = 0.8 * s.camera.orthoHeight * 400 / 300 + 1;  // more than 80% of the width
    EXPECT_THROW(layoutAnnotations(s, 400, 300, {}), InputError);
    s.annotations.scaleBarMm = s.camera.orthoHeight / 300;  // one pixel
    EXPECT_THROW(layoutAnnotations(s, 400, 300, {}), InputError);
    // A figure too narrow for the bar's label (the studio's view squeezed between docks): refused,
    // so the view leaves the bar out instead of cutting its label.
    Scene narrow = demoScene(makeDemoVolume(48), 40, 300);
    narrow.annotations.scaleBarMm = narrow.camera.orthoHeight * 0.25;  // 10 pixels: the bar fits, "NN mm" does not
    EXPECT_THROW(layoutAnnotations(narrow, 40, 300, {}), InputError);
}

TEST(Annotations, AutomaticCornerAvoidsTheFigure) {
    const Volume v = makeDemoVolume(48);
    Scene s = demoScene(v, 200, 200);
    s.render.background = {1, 1, 1, 1};
    s.annotations.scaleBarMm = 20;
    // A preview whose content fills all but the top-left quarter: the bar goes top left.
    Image preview(50, 50);
    for (int y = 0; y < 50; ++y)
        for (int x = 0; x < 50; ++x) {
            float* p = preview.at(x, y);
            const bool topLeft = x < 25 && y >= 25;  // rows bottom-up
            for (int k = 0; k < 4; ++k) p[k] = topLeft ? 1.0f : (k == 3 ? 1.0f : 0.2f);
        }
    AnnotationInputs in;
    in.preview = &preview;
    const AnnotationLayout l = layoutAnnotations(s, 200, 200, in);
    EXPECT_LT(l.barHi.x, 100);
    EXPECT_LT(l.barHi.y, 100);
    s.annotations.scaleBarCorner = FigureCorner::BottomRight;  // given: kept
    const AnnotationLayout g = layoutAnnotations(s, 200, 200, in);
    EXPECT_GT(g.barLo.x, 100);
    EXPECT_GT(g.barLo.y, 100);
}

TEST(Annotations, PatientDirections) {
    EXPECT_EQ(patientDirection({1, 0, 0}), "L");
    EXPECT_EQ(patientDirection({-1, 0, 0}), "R");
    EXPECT_EQ(patientDirection({0, -1, 0}), "A");
    EXPECT_EQ(patientDirection({0, 0, 1}), "S");
    EXPECT_EQ(patientDirection({0.8, -0.6, 0}), "LA");
    EXPECT_EQ(patientDirection({0.95, 0, -0.31}), "L");  // 18 degrees off: one letter
}

TEST(Annotations, LettersNameTheViewAndAreLeftOutWhenTheOrientationIsAGuess) {
    const Volume v = makeDemoVolume(48);
    Scene s = demoScene(v, 320, 240);
    s.annotations.orientationLetters = true;
    const AnnotationLayout l = layoutAnnotations(s, 320, 240, {});
    ASSERT_EQ(l.letters.size(), 4u);
    // The anterior view: the patient's right on the viewer's left, superior up.
    EXPECT_EQ(l.letters[0].text, "R");
    EXPECT_EQ(l.letters[1].text, "L");
    EXPECT_EQ(l.letters[2].text, "S");
    EXPECT_EQ(l.letters[3].text, "I");
    EXPECT_LT(l.letters[0].pos.x, 40);
    EXPECT_GT(l.letters[1].pos.x, 280);
    s.camera.setStandardView(StandardView::Left, v.extent(), v.displayAxes());
    const AnnotationLayout left = layoutAnnotations(s, 320, 240, {});
    EXPECT_EQ(left.letters[0].text, "A");
    EXPECT_EQ(left.letters[1].text, "P");
    AnnotationInputs guess;
    guess.orientationKnown = false;
    const AnnotationLayout u = layoutAnnotations(s, 320, 240, guess);
    EXPECT_TRUE(u.letters.empty());
    ASSERT_EQ(u.notes.size(), 1u);
    EXPECT_NE(u.notes[0].find("--orient"), std::string::npos);
}

TEST(Annotations, BandsDrawWhatTheWholeFigureDraws) {
    const Volume v = makeDemoVolume(48);
    Scene s = demoScene(v, 257, 190);
    s.annotations.scaleBarMm = 30;
    s.annotations.orientationLetters = true;
    const AnnotationLayout l = layoutAnnotations(s, 257, 190, {});
    const Image whole = annotationLayer(l);
    // The same layout drawn into bands of 7 rows, top to bottom, put together.
    Image joined(257, 190);
    for (int top = 0; top < 190; top += 7) {
        Image band(257, std::min(7, 190 - top));
        Canvas c(band, top);
        drawAnnotations(c, l);
        for (int y = 0; y < band.height; ++y)
            for (int x = 0; x < 257; ++x)
                for (int k = 0; k < 4; ++k) joined.at(x, 190 - 1 - (top + y))[k] = band.at(x, band.height - 1 - y)[k];
    }
    const ImageDifference d = compareImages(whole, joined);
    EXPECT_EQ(d.maxAbs, 0.0);
    double ink = 0;
    for (std::size_t i = 3; i < whole.pixels.size(); i += 4) ink += whole.pixels[i];
    EXPECT_GT(ink, 100.0);  // something was drawn
}

TEST(Annotations, FlatFigureIsTheLayersWithTheAnnotationsOnTop) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    Renderer& r = test::renderer();
    r.setVolume(v);
    Scene s = demoScene(*v, 128, 96);
    s.render.background = {1, 1, 1, 1};
    s.annotations.scaleBarMm = 40;
    s.annotations.orientationLetters = true;
    const AnnotationLayout l = planAnnotations(r, s, 128, 96, true);
    r.render(s, 128, 96);
    Image flat = r.readImage();
    Canvas c(flat);
    drawAnnotations(c, l);
    std::vector<Layer> layers = renderLayers(r, s, 128, 96);
    layers.push_back({"Annotations", annotationLayer(l)});
    const ImageDifference d = compareImages(flat, flattenLayers(layers));
    EXPECT_LT(d.maxAbs, 1.0 / 255);
    // The bar's corner holds none of the figure: the preview says where the figure is.
    EXPECT_TRUE(l.barHi.x < l.contentLo.x || l.barLo.x > l.contentHi.x || l.barHi.y < l.contentLo.y ||
                l.barLo.y > l.contentHi.y || l.contentHi.x - l.contentLo.x > 0.9 * 128);
}
