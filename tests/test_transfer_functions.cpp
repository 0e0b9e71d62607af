// Transfer functions from 3D Slicer and ParaView (TransferFunctionIO.h): Slicer's CT-Bone and
// CT-Muscle read from a presets.xml this test writes in Slicer's format, sampled on a synthetic
// HU volume against the curves' own linear interpolation; exact round trips through .vp.json
// and ParaView JSON; malformed files of each format refused naming the field; renders.
#include "CliRun.h"
#include "SlicerPresets.h"
#include "TestUtil.h"

#include "halo/Error.h"
#include "halo/SceneIO.h"
#include "halo/TransferFunctionIO.h"

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace halo;

namespace {

const char* kPresetsXml = test::kSlicerPresetsXml;

fs::path outDir() {
    fs::path d = fs::path(HALO_TEST_OUTPUT) / "transfer-functions";
    fs::create_directories(d);
    return d;
}

// Inputs go to a folder of this process (ctest runs the cases in parallel processes).
fs::path writeFile(const std::string& name, const std::string& text) {
    return test::writeTextFile(test::processTempDir("halo-tf-"), name, text);
}

// A synthetic CT in HU (no HU CT is in the shared data: the UNC head holds 0..3272 with no
// rescale): air -1000 around a soft-tissue sphere (40 HU) on the left and a bone sphere (700 HU)
// on the right.
Volume huPhantom(int n = 48) {
    Volume v({n, n, n}, VoxelType::Int16);
    const glm::dvec3 soft(0.3 * n, 0.5 * n, 0.5 * n), bone(0.7 * n, 0.5 * n, 0.5 * n);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const glm::dvec3 c(i + 0.5, j + 0.5, k + 0.5);
                double hu = -1000;
                if (glm::length(c - soft) < 0.18 * n) hu = 40;
                if (glm::length(c - bone) < 0.18 * n) hu = 700;
                v.setValue(i, j, k, hu);
            }
    v.modality = "CT";
    v.updateStatistics();
    return v;
}

// The curve's own linear interpolation between two stated points, in HU.
double lerpHu(double x, double x0, double y0, double x1, double y1) { return y0 + (y1 - y0) * (x - x0) / (x1 - x0); }

} // namespace

TEST(TransferFunctionIO, SlicerCtBoneOnHuVolume) {
    const auto presets = readTransferFunctionFile(writeFile("presets.xml", kPresetsXml).string());
    ASSERT_EQ(presets.size(), 2u);
    const Volume v = huPhantom(16);
    ASSERT_TRUE(holdsHounsfieldUnits(v));
    Scene s;
    std::vector<std::string> notes;
    applyTransferFunction(pickTransferFunction(presets, "CT-Bone", "presets.xml"), v, s, &notes);
    auto alphaAt = [&](double hu) { return s.transferFunction.evaluate(v.normalized(hu)).a; };
    // Done when (issue 40): opacity 0 below -16 HU and above 0.7 at 641 HU.
    for (double hu : {-1000.0, -500.0, -100.0, -16.5}) EXPECT_EQ(alphaAt(hu), 0.0) << hu << " HU";
    EXPECT_GT(alphaAt(641.385), 0.7);
    // Between the points, against the curve's stated points (metric: absolute opacity, 1e-9).
    for (double hu : {0.0, 40.0, 300.0, 641.385})
        EXPECT_NEAR(alphaAt(hu), lerpHu(hu, -16.4458, 0, 641.385, 0.715686), 1e-9) << hu << " HU";
    EXPECT_NEAR(alphaAt(700), lerpHu(700, 641.385, 0.715686, 3071, 0.705882), 1e-9);  // cut at the range's end
    const glm::dvec4 c = s.transferFunction.evaluate(v.normalized(641.385));
    EXPECT_NEAR(c.r, 0.905882, 1e-9);
    EXPECT_NEAR(c.g, 0.815686, 1e-9);
    EXPECT_NEAR(c.b, 0.552941, 1e-9);
    // The shading terms, and the points beyond the volume's range noted.
    EXPECT_TRUE(s.render.shading);
    EXPECT_EQ(s.render.lighting, (Lighting{0.1, 0.9, 0.2, 10}));
    ASSERT_FALSE(notes.empty());
    EXPECT_NE(notes[0].find("outside the volume's range"), std::string::npos) << notes[0];
}

TEST(TransferFunctionIO, SlicerCtMuscleOnHuVolume) {
    const auto presets = readTransferFunctionFile(writeFile("presets.xml", kPresetsXml).string());
    const Volume v = huPhantom(16);
    Scene s;
    applyTransferFunction(pickTransferFunction(presets, "CT-Muscle", "presets.xml"), v, s);
    auto alphaAt = [&](double hu) { return s.transferFunction.evaluate(v.normalized(hu)).a; };
    EXPECT_EQ(alphaAt(-160), 0.0);
    EXPECT_NEAR(alphaAt(40), lerpHu(40, -155.407, 0, 217.641, 0.676471), 1e-9);
    EXPECT_NEAR(alphaAt(300), lerpHu(300, 217.641, 0.676471, 419.736, 0.833333), 1e-9);
    // Muscle shows at soft-tissue values where the bone preset is nearly clear.
    EXPECT_GT(alphaAt(40), 0.3);
}

TEST(TransferFunctionIO, PickingNamesThePresets) {
    const auto presets = readTransferFunctionFile(writeFile("presets.xml", kPresetsXml).string());
    try {
        pickTransferFunction(presets, "CT-AAA", "presets.xml");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "presets.xml: no preset 'CT-AAA' (it holds 'CT-Bone', 'CT-Muscle')");
    }
    EXPECT_THROW(pickTransferFunction(presets, "", "presets.xml"), InputError);
}

namespace {
Scene sceneWithRamp() {
    Scene s;
    s.transferFunction = ColorRamp({{0.0, {0, 0, 0, 0}}, {0.3, {0.9, 0.6, 0.5, 0.0}}, {0.31, {0.95, 0.72, 0.62, 0.02}},
                                    {0.6, {1.0 / 3.0, 0.15, 0.12, 0.14}}, {0.8, {1, 0.97, 0.9, 0.6}}, {1.0, {1, 1, 1, 0.9}}});
    s.render.shading = false;
    s.render.lighting = Lighting{0.21, 0.66, 0.37, 17.5};
    return s;
}

void expectSameRamp(const ColorRamp& a, const ColorRamp& b) {
    ASSERT_EQ(a.points().size(), b.points().size());
    for (std::size_t i = 0; i < a.points().size(); ++i) {
        EXPECT_NEAR(a.points()[i].pos, b.points()[i].pos, 1e-12) << i;
        for (int c = 0; c < 4; ++c) EXPECT_EQ(a.points()[i].rgba[c], b.points()[i].rgba[c]) << i;
    }
}
} // namespace

// Exports re-import exactly: the preset in data units bit for bit; the ramp's positions within
// 1e-12 (x = lo + pos*(hi - lo) and back), its colours and opacities bit for bit.
TEST(TransferFunctionIO, VpJsonAndParaViewRoundTripsAreExact) {
    const Scene s = sceneWithRamp();
    const double lo = -1024, hi = 3071;
    const auto p = presetFromScene(s, lo, hi, "figure look");
    for (const char* name : {"look.vp.json", "look.json"}) {
        const fs::path f = test::processTempDir("halo-tf-") / name;
        writeTransferFunctionFile(f.string(), p);
        const auto back = readTransferFunctionFile(f.string());
        ASSERT_EQ(back.size(), 1u) << name;
        EXPECT_EQ(back[0].name, "figure look");
        EXPECT_EQ(back[0].opacity, p.opacity) << name;
        EXPECT_EQ(back[0].color, p.color) << name;
        EXPECT_TRUE(back[0].notes.empty()) << name;
        expectSameRamp(rampFromPreset(back[0], lo, hi), s.transferFunction);
        if (std::string(name) == "look.vp.json") {
            EXPECT_EQ(back[0].shade, std::optional<bool>(false));
            EXPECT_EQ(back[0].lighting, s.render.lighting);
        }
    }
}

// Found by the studio's random-use run (issue 41, seed 1): a ramp point dragged onto its
// neighbour makes a step (two points at one position); exported, it is two points at one x, and
// the import kept only the step's right side, so the ramp rose to it from the point before. And a
// window/level drag pushes points onto the range's end (a clock seed: six at 1), of which it kept
// the last only. Every point comes back, in order, through both formats (positions within 1e-12,
// values bit for bit).
TEST(TransferFunctionIO, AStepInTheRampRoundTrips) {
    Scene s;
    s.transferFunction = ColorRamp({{0.0, {0, 0, 0, 0}},
                                    {0.43, {0.8, 0.15, 0.12, 0}},
                                    {0.5, {0.85, 0.18, 0.15, 0.14}},
                                    {0.5, {0.855, 0.249, 0.212, 0.512}},
                                    {1.0, {0.8, 0.15, 0.12, 0}},
                                    {1.0, {0.9, 0.85, 0.75, 0.01}},
                                    {1.0, {1, 1, 1, 1}}});
    const double lo = -1024, hi = 3071;
    const auto p = presetFromScene(s, lo, hi, "step");
    for (const char* name : {"step.vp.json", "step.json"}) {
        const fs::path f = test::processTempDir("halo-tf-") / name;
        writeTransferFunctionFile(f.string(), p);
        const auto back = readTransferFunctionFile(f.string());
        ASSERT_EQ(back.size(), 1u) << name;
        expectSameRamp(rampFromPreset(back[0], lo, hi), s.transferFunction);
    }
    // A step in one curve only: the other curve's value is on both sides.
    TransferFunctionPreset q;
    q.opacity = {{0, 0}, {10, 0.2}, {10, 0.9}, {20, 1}};
    q.color = {{0, {0, 0, 0}}, {20, {1, 1, 1}}};
    const ColorRamp ramp = rampFromPreset(q, 0, 20);
    const auto& r = ramp.points();
    ASSERT_EQ(r.size(), 4u);
    EXPECT_EQ(r[1].pos, 0.5);
    EXPECT_EQ(r[2].pos, 0.5);
    EXPECT_EQ(r[1].rgba, glm::dvec4(0.5, 0.5, 0.5, 0.2));
    EXPECT_EQ(r[2].rgba, glm::dvec4(0.5, 0.5, 0.5, 0.9));
}

TEST(TransferFunctionIO, SlicerVpTextFile) {
    const auto f = writeFile("bone.vp", "1\n1\n0.9\n0.1\n0.2\n10\n8 -3024 0 -16.4458 0 641.385 0.715686 3071 0.705882\n"
                                        "4 0 1 255 0.5\n8 -3024 0 0 0 3071 1 1 1\n");
    const auto p = readTransferFunctionFile(f.string());
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].name, "bone");
    EXPECT_EQ(p[0].opacity.size(), 4u);
    EXPECT_EQ(p[0].opacity[2], (DataOpacityPoint{641.385, 0.715686}));
    EXPECT_EQ(p[0].color.size(), 2u);
    EXPECT_EQ(p[0].lighting, (Lighting{0.1, 0.9, 0.2, 10}));  // the file's order: diffuse before ambient
    ASSERT_EQ(p[0].notes.size(), 1u);  // gradient opacity 0.5 at 255 is left out
    EXPECT_NE(p[0].notes[0].find("gradient opacity"), std::string::npos);
}

TEST(TransferFunctionIO, ParaViewMapWithoutOpacityAndItsNotes) {
    const auto f = writeFile("cool.json", R"([{"Name":"Cool","ColorSpace":"Diverging","NanColor":[1,1,0],
        "RGBPoints":[-1,0.23,0.299,0.754, 1,0.706,0.016,0.15]},{"Name":"Gray","RGBPoints":[0,0,0,0,255,1,1,1],"Points":[0,0,0.5,0,255,1,0.5,0]}])");
    const auto p = readTransferFunctionFile(f.string());
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[0].name, "Cool");
    EXPECT_EQ(p[0].opacity, (std::vector<DataOpacityPoint>{{-1, 0}, {1, 1}}));
    EXPECT_EQ(p[0].notes.size(), 3u);  // no opacity, colour space, NaN colour
    EXPECT_EQ(p[1].opacity, (std::vector<DataOpacityPoint>{{0, 0}, {255, 1}}));
    EXPECT_TRUE(p[1].notes.empty());
}

namespace {
std::string errorOf(const std::string& name, const std::string& text) {
    try {
        readTransferFunctionFile(writeFile(name, text).string());
    } catch (const InputError& e) {
        const std::string m = e.what();
        return m.substr(m.find(name));  // from the file's name on
    }
    return "(no error)";
}
} // namespace

// Malformed files of each format (wrong count, missing attribute, bad number), refused naming
// the file, the preset and the field: compared as whole messages.
TEST(TransferFunctionIO, MalformedFilesNameTheField) {
    EXPECT_EQ(errorOf("presets.xml", R"(<MRML><VolumeProperty name="CT-Bone" scalarOpacity="8 -3024 0 -16 0 641 0.7 3071" colorTransfer="4 0 1 1 1"/></MRML>)"),
              "presets.xml: VolumeProperty 'CT-Bone': scalarOpacity: 7 numbers after the count 8");
    EXPECT_EQ(errorOf("presets.xml", R"(<MRML><VolumeProperty name="CT-Bone" scalarOpacity="2 0 0"/></MRML>)"),
              "presets.xml: VolumeProperty 'CT-Bone': colorTransfer: missing (the attribute is required)");
    EXPECT_EQ(errorOf("presets.xml", R"(<MRML><VolumeProperty name="CT-Bone" scalarOpacity="2 0 0" colorTransfer="4 0 1 x 1"/></MRML>)"),
              "presets.xml: VolumeProperty 'CT-Bone': colorTransfer: 'x' is not a number");
    EXPECT_EQ(errorOf("bad.vp", "1\n1\n0.9\n0.1\n0.2\n10\n6 0 0 1 1\n2 0 1\n4 0 1 1 1\n"),
              "bad.vp: line 7 (scalarOpacity): 4 numbers after the count 6");
    EXPECT_EQ(errorOf("bad.vp", "1\n1\n0.9\n0.1\n0.2\n10\n4 0 0 1 1\n2 0 1\n"),
              "bad.vp: line 9 (colorTransfer): missing (a .vp file has 9 lines)");
    EXPECT_EQ(errorOf("bad.vp", "1\n1\nzero\n0.1\n0.2\n10\n4 0 0 1 1\n2 0 1\n4 0 1 1 1\n"),
              "bad.vp: line 3 (diffuse): 'zero' is not a number");
    const std::string vp = R"({"@schema":"x","volumeProperties":[{"components":[{"scalarOpacity":{"points":[{"x":0,"y":0}]},
        "rgbTransferFunction":{"points":[{"x":0,"color":COLOR}]}}]}]})";
    auto withColor = [&](const std::string& c) { return std::string(vp).replace(vp.find("COLOR"), 5, c); };
    EXPECT_EQ(errorOf("bad.vp.json", withColor("[1,1]")),
              "bad.vp.json: volume property 'bad': volumeProperties[0].components[0].rgbTransferFunction.points[0].color: 2 numbers (expected r, g, b)");
    EXPECT_EQ(errorOf("bad.vp.json", withColor("[1,\"1\",1]")),
              "bad.vp.json: volume property 'bad': volumeProperties[0].components[0].rgbTransferFunction.points[0].color[1]: expected a number, found '1'");
    EXPECT_EQ(errorOf("bad.vp.json", R"({"volumeProperties":[{"components":[{"scalarOpacity":{"points":[{"x":0}]}}]}]})"),
              "bad.vp.json: volume property 'bad': volumeProperties[0].components[0].scalarOpacity.points[0].y: missing");
    EXPECT_EQ(errorOf("bad.json", R"([{"Name":"Jet","RGBPoints":[0,0,0,1,1,1,0]}])"),
              "bad.json: map 'Jet': RGBPoints: 7 numbers, not a positive multiple of 4 (x, r, g, b per point)");
    EXPECT_EQ(errorOf("bad.json", R"([{"Name":"Jet","Points":[0,0,0.5,0]}])"), "bad.json: map 'Jet': RGBPoints: missing");
    EXPECT_EQ(errorOf("bad.json", R"([{"Name":"Jet","RGBPoints":[0,0,0,1,1,1,null,0]}])"),
              "bad.json: map 'Jet': RGBPoints[6]: expected a number, found null");
    // Found by fuzz_transfer_function: a number beyond a double, and a .vp interpolation beyond an int.
    EXPECT_EQ(errorOf("bad.json", R"([{"Name":"Jet","RGBPoints":[1e999,0,0,0]}])").rfind("bad.json: not JSON (", 0), 0u);
    EXPECT_NO_THROW(parseTransferFunctions("1e60\n1\n0.9\n0.1\n0.2\n10\n4 0 0 1 1\n2 0 1\n4 0 1 1 1\n",
                                           TransferFunctionFormat::SlicerVp, "big.vp"));
}

namespace {
// A ball of soft tissue (40 HU, radius 0.4 n) in air with a ball of bone (700 HU, radius 0.16 n)
// at its centre.
std::shared_ptr<Volume> boneInSoftTissue(int n) {
    auto v = std::make_shared<Volume>(glm::ivec3(n), VoxelType::Int16);
    const glm::dvec3 c(0.5 * n);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const double r = glm::length(glm::dvec3(i + 0.5, j + 0.5, k + 0.5) - c);
                v->setValue(i, j, k, r < 0.16 * n ? 700 : r < 0.4 * n ? 40 : -1000);
            }
    v->modality = "CT";
    v->updateStatistics();
    return v;
}

// Chromaticity r/(r+g+b), g/(r+g+b) of a pixel or a colour: what shading (white light) keeps.
glm::dvec2 chroma(glm::dvec3 c) { return glm::dvec2(c.r, c.g) / std::max(c.r + c.g + c.b, 1e-9); }
} // namespace

// Renders of the phantom with CT-Bone and CT-Muscle (written to test-output/transfer-functions/),
// the presets' specular term set to 0 so that a pixel is its colours scaled by the shading (white
// light keeps the chromaticity r/(r+g+b), g/(r+g+b)). Metric: how far the middle pixel (the ray
// through the soft tissue into the bone) lies from the preset's colour at 40 HU towards its colour
// at 700 HU, in chromaticity (projected on the line between them; 0: soft tissue only, 1: bone). CT-Muscle stops the rays
// in the soft tissue: below 0.05, and its chromaticity within 0.03 of the 40 HU colour. CT-Bone
// lets them through to the bone: above 0.25 (the soft tissue stays a faint red veil).
TEST(TransferFunctionIO, RendersShowBoneAndMuscle) {
    const auto presets = readTransferFunctionFile(writeFile("presets.xml", kPresetsXml).string());
    const auto v = boneInSoftTissue(64);
    test::renderer().setVolume(v);
    for (const char* name : {"CT-Bone", "CT-Muscle"}) {
        Scene s = test::sceneFor(*v, 128, 128);
        s.halos.clear();
        applyTransferFunction(pickTransferFunction(presets, name, "presets.xml"), *v, s);
        s.render.lighting.specular = 0;
        test::renderer().render(s, 128, 128);
        const Image img = test::renderer().readImage();
        writeImage((outDir() / (std::string(name) + ".png")).string(), img);
        const float* m = img.at(64, 64);
        const glm::dvec2 mid = chroma({m[0], m[1], m[2]});
        const glm::dvec2 soft = chroma(glm::dvec3(s.transferFunction.evaluate(v->normalized(40))));
        const glm::dvec2 bone = chroma(glm::dvec3(s.transferFunction.evaluate(v->normalized(700))));
        const double towardsBone = glm::dot(mid - soft, bone - soft) / glm::dot(bone - soft, bone - soft);
        std::printf("%s: middle pixel chromaticity %.3f %.3f; 40 HU %.3f %.3f, 700 HU %.3f %.3f: %.3f of the way to bone\n",
                    name, mid.x, mid.y, soft.x, soft.y, bone.x, bone.y, towardsBone);
        EXPECT_GT(m[3], 0.99f) << name;
        if (std::string(name) == "CT-Bone") {
            EXPECT_GT(towardsBone, 0.25);
        } else {
            EXPECT_LT(towardsBone, 0.05);
            EXPECT_LT(glm::length(mid - soft), 0.03);
        }
    }
}

// halo-render --tf-import FILE --tf-preset NAME on a HU volume (an NRRD of the phantom written
// here): the saved scene's transfer function is the preset through the volume's range [-1000,
// 700], exactly as rampFromPreset gives it; a missing preset and --tf-preset alone are refused.
TEST(TransferFunctionIO, HaloRenderImportsAPresetByName) {
    const fs::path dir = test::processTempDir("halo-tf-");
    const Volume v = huPhantom(24);
    {
        std::ofstream raw(dir / "hu.raw", std::ios::binary);
        raw.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.byteSize()));
    }
    test::writeTextFile(dir, "hu.nhdr", "NRRD0004\ntype: int16\ndimension: 3\nsizes: 24 24 24\nspacings: 1 1 1\n"
                                        "encoding: raw\nendian: little\ndata file: hu.raw\n");
    const std::string presets = writeFile("presets.xml", kPresetsXml).string();
    const std::string scene = (dir / "scene.json").string();
    const auto r = test::runHaloRender("--volume " + (dir / "hu.nhdr").string() + " --tf-import " + presets +
                                       " --tf-preset CT-Bone --no-halos --size 32x32 --out " + (dir / "bone.png").string() +
                                       " --save-scene " + scene);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("transfer function 'CT-Bone'"), std::string::npos) << r.err;
    const Scene s = readSceneFile(scene);
    const auto p = readTransferFunctionFile(presets);
    EXPECT_TRUE(s.transferFunction == rampFromPreset(p[0], -1000, 700));
    EXPECT_EQ(s.render.lighting, (Lighting{0.1, 0.9, 0.2, 10}));
    const auto missing = test::runHaloRender("--volume " + (dir / "hu.nhdr").string() + " --tf-import " + presets +
                                             " --tf-preset CT-AAA --out " + (dir / "x.png").string());
    EXPECT_EQ(missing.code, 3);
    EXPECT_NE(missing.err.find("no preset 'CT-AAA' (it holds 'CT-Bone', 'CT-Muscle')"), std::string::npos) << missing.err;
    EXPECT_EQ(test::runHaloRender("--tf-preset CT-Bone --out " + (dir / "x.png").string()).code, 2);
}

// Window/level (the view's Ctrl+right-drag): against its definition, p' = mid + shift + (p - mid)
// * factor about the middle of the first and last point, kept in [0, 1]; exact (1e-15).
TEST(TransferFunctionIO, WindowLevelMovesAndSpreadsThePoints) {
    const ColorRamp r({{0.2, {1, 0, 0, 0}}, {0.4, {0, 1, 0, 0.5}}, {0.6, {0, 0, 1, 1}}});
    const ColorRamp w = windowLevel(r, 0.1, 0.5);
    ASSERT_EQ(w.points().size(), 3u);
    const double expected[] = {0.4 + 0.1 - 0.1, 0.4 + 0.1, 0.4 + 0.1 + 0.1};
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(w.points()[i].pos, expected[i], 1e-15) << i;
        EXPECT_EQ(w.points()[i].rgba, r.points()[i].rgba) << i;
    }
    const ColorRamp wide = windowLevel(r, 0, 4);  // 0.4 -/+ 0.8: clamped to the ends
    EXPECT_EQ(wide.points().front().pos, 0.0);
    EXPECT_EQ(wide.points().back().pos, 1.0);
}
