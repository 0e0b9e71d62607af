// orientationFromViews (Set orientation… in the studio): over every display the studio can show
// (the 48 axis permutations and flips) and every true orientation (the same 48), the two views a
// user would click give an orientation with which the anterior view shows the face, superior up.
// The two views cannot tell left from right: exactly half of the 48 come back as themselves, the
// others as their left-right mirror, by the stated rule. Exact (signed permutations): no threshold.
#include <gtest/gtest.h>

#include <set>

#include "halo/Scene.h"

using namespace halo;

namespace {

const StandardView kViews[6] = {StandardView::Anterior, StandardView::Posterior, StandardView::Left,
                                StandardView::Right,    StandardView::Superior,  StandardView::Inferior};

/// The 48 orientation codes: every permutation of the three patient axes, each either way.
std::vector<std::string> allCodes() {
    std::vector<std::string> out;
    const char pos[3] = {'L', 'P', 'S'}, neg[3] = {'R', 'A', 'I'};
    int perm[3] = {0, 1, 2};
    do {
        for (int signs = 0; signs < 8; ++signs) {
            std::string c;
            for (int a = 0; a < 3; ++a) c += (signs >> a & 1) ? neg[perm[a]] : pos[perm[a]];
            out.push_back(c);
        }
    } while (std::next_permutation(perm, perm + 3));
    return out;
}

glm::dmat3 axes(const std::string& code) {
    glm::dmat3 m;
    EXPECT_TRUE(parseOrientation(code, m)) << code;
    return m;
}

/// The view whose eye stands on the side `worldDir` points to (camera's own +z, as rendered).
StandardView viewFacing(glm::dvec3 worldDir) {
    for (StandardView v : kViews) {
        Camera c;
        c.setStandardView(v, glm::dvec3(1));
        if (glm::length(c.rotation * glm::dvec3(0, 0, 1) - worldDir) < 1e-9) return v;
    }
    ADD_FAILURE() << "no standard view looks from (" << worldDir.x << ", " << worldDir.y << ", " << worldDir.z << ")";
    return StandardView::Anterior;
}

} // namespace

TEST(OrientationFromViews, EveryDisplayAndEveryTruth) {
    const std::vector<std::string> codes = allCodes();
    ASSERT_EQ(codes.size(), 48u);
    Camera anteriorView;
    anteriorView.setStandardView(StandardView::Anterior, glm::dvec3(1));
    const glm::dvec3 eyeOfAnterior = anteriorView.rotation * glm::dvec3(0, 0, 1);
    const glm::dvec3 upOfAnterior = anteriorView.rotation * glm::dvec3(0, 1, 0);
    for (const std::string& shown : codes) {
        const glm::dmat3 A = axes(shown);
        int exact = 0;
        for (const std::string& truth : codes) {
            SCOPED_TRACE("shown as " + shown + ", truly " + truth);
            const glm::dmat3 T = axes(truth);
            // The index directions towards the face and the top of the head, and where the
            // display puts them now: the user clicks the views seen from there.
            const glm::dvec3 face = glm::transpose(T) * glm::dvec3(0, -1, 0), crown = glm::transpose(T) * glm::dvec3(0, 0, 1);
            const auto got = orientationFromViews(A, viewFacing(A * face), viewFacing(A * crown));
            ASSERT_TRUE(got.has_value());
            const glm::dmat3 R = axes(*got);
            // Shown with R, the anterior view's eye faces the face and its up is the top of the head.
            EXPECT_LT(glm::length(R * face - eyeOfAnterior), 1e-12) << *got;
            EXPECT_LT(glm::length(R * crown - upOfAnterior), 1e-12) << *got;
            // R is the truth or its left-right mirror.
            glm::dmat3 mirrored = T;
            for (int c = 0; c < 3; ++c) mirrored[c].x = -mirrored[c].x;
            ASSERT_TRUE(R == T || R == mirrored) << *got;
            // Which one: the axis that points left or right keeps the side it is shown towards
            // now, or (shown along another axis) the display's handedness.
            int lr = 0;
            while (T[lr].x == 0) ++lr;
            const bool keepsSide = A[lr].x != 0 ? (A[lr].x > 0) == (T[lr].x > 0)
                                                : (glm::determinant(A) > 0) == (glm::determinant(T) > 0);
            EXPECT_EQ(R == T, keepsSide) << *got;
            exact += R == T;
        }
        EXPECT_EQ(exact, 24) << shown;  // 6 front views x 4 top views tell 24 of the 48 apart
    }
}

TEST(OrientationFromViews, TheCtHeadShownAsLpsBecomesLpi) {
    // The UNC CT head (its slices run head to toe) shown as LPS: the face is seen, upside down,
    // from the anterior view, the top of the head from the inferior one.
    EXPECT_EQ(orientationFromViews(glm::dmat3(1.0), StandardView::Anterior, StandardView::Inferior), "LPI");
    // Already right: nothing changes.
    EXPECT_EQ(orientationFromViews(axes("LPI"), StandardView::Anterior, StandardView::Superior), "LPI");
    EXPECT_EQ(orientationFromViews(glm::dmat3(1.0), StandardView::Anterior, StandardView::Superior), "LPS");
}

TEST(OrientationFromViews, PicksAlongOneAxisAreRejected) {
    std::set<std::string> distinct;
    int rejected = 0;
    for (StandardView front : kViews)
        for (StandardView top : kViews) {
            const auto got = orientationFromViews(glm::dmat3(1.0), front, top);
            const bool sameAxis = front == top || (int(front) ^ 1) == int(top);  // pairs: A/P, L/R, S/I
            EXPECT_EQ(got.has_value(), !sameAxis) << standardViewName(front) << ", " << standardViewName(top);
            if (got) distinct.insert(*got);
            else ++rejected;
        }
    EXPECT_EQ(rejected, 12);
    EXPECT_EQ(distinct.size(), 24u);  // every consistent pair gives an orientation of its own
}
