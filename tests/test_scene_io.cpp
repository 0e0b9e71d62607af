// Scene and preset files: round trips, versions, and bad files rejected with the JSON path.
#include <gtest/gtest.h>

#include "halo/Error.h"
#include "halo/SceneIO.h"
#include "halo/Volume.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace halo;

namespace {

std::string minimal(int version = 2) {
    return R"({"format": "halo-studio-scene", "version": )" + std::to_string(version) + "}";
}

std::string errorOf(const std::string& text) {
    try {
        sceneFromJson(text, "test.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(SceneIO, RoundTripKeepsEverything) {
    Scene s;
    s.transferFunction = ColorRamp({{0.1, {1, 0, 0, 0}}, {0.7, {0.5, 0.5, 1, 0.8}}});
    s.camera.projection = Projection::Perspective;
    s.camera.orbit(30, 20);
    s.camera.distance = 321.5;
    s.render.sampleDistance = 0.25;
    s.render.shading = false;
    s.render.transparentBackground = true;
    s.render.gradientSmoothing = 1.25;
    s.volume.builtin.clear();
    s.volume.path = "/data/cd";
    s.volume.series = "1.2.840.1.2.3";
    s.width = 640;
    s.height = 480;
    HaloParams h;
    h.name = "Bone";
    h.type = HaloType::Occlusive;
    h.valueInfluence.setPoints({{0.5, 0}, {0.6, 1}});
    h.directionalInfluence.ranges.push_back({45, 60, 20});
    h.focus = {true, {1, 2, 3}, 20, 0};
    h.alpha = 16;
    h.beta = 0.5;
    h.gradientScale = 7.5;
    h.spread = 0.95;
    h.profile = ColorRamp({{0, {0, 0, 0, 0}}, {1, {0.1, 0.2, 0.3, 1}}});
    h.opacityScale = 0.7;
    h.depthFade = {true, 0.1, 0.7, 0.3, {0.2, 0.3, 0.4}, 0.5};
    s.halos = {h, HaloParams{}};
    s.haloSettings = {8, 5};
    const Scene back = sceneFromJson(sceneToJson(s), "mem");
    EXPECT_EQ(back.transferFunction, s.transferFunction);
    EXPECT_EQ(back.halos, s.halos);
    EXPECT_EQ(back.haloSettings, s.haloSettings);
    EXPECT_EQ(back.render, s.render);
    EXPECT_EQ(back.volume, s.volume);
    EXPECT_EQ(back.width, 640);
    EXPECT_NEAR(back.camera.rotation.x, s.camera.rotation.x, 1e-12);
    EXPECT_EQ(back.camera.projection, Projection::Perspective);
}

// Found by the studio's random-use run (seed 41, issue 41): a camera turned by dragging reloaded
// an ulp off, as the reader divided the (already unit) quaternion by its length again. Every pose
// of 200 orbits must now reload exactly (==, no tolerance), and a non-unit one is still normalised.
TEST(SceneIO, CameraRotationReloadsExactly) {
    Scene s;
    int inexact = 0;
    for (int i = 0; i < 200; ++i) {
        s.camera.orbit(7.3 + i * 0.01, -3.1);
        const Scene back = sceneFromJson(sceneToJson(s), "mem");
        if (!(back.camera == s.camera)) ++inexact;
    }
    EXPECT_EQ(inexact, 0);
    const Scene scaled = sceneFromJson(R"({"format": "halo-studio-scene", "version": 13,
        "camera": {"rotation": [2, 0, 0, 0]}})", "mem");
    EXPECT_EQ(scaled.camera.rotation, glm::dquat(1, 0, 0, 0));
}

// The same for a cut's normal (seed 4 of the random-use run): 200 unit normals in many directions
// reload exactly; one of length 2 is still made unit.
TEST(SceneIO, ClipPlaneNormalReloadsExactly) {
    Scene s;
    s.clipping.planes.resize(1);
    int inexact = 0;
    for (int i = 0; i < 200; ++i) {
        s.clipping.planes[0].normal = glm::normalize(glm::dvec3(std::sin(i * 0.7), std::cos(i * 1.3), 0.1 + i * 0.01));
        const Scene back = sceneFromJson(sceneToJson(s), "mem");
        if (!(back.clipping == s.clipping)) ++inexact;
    }
    EXPECT_EQ(inexact, 0);
    s.clipping.planes[0].normal = {0, 2, 0};
    EXPECT_EQ(sceneFromJson(sceneToJson(s), "mem").clipping.planes[0].normal, glm::dvec3(0, 1, 0));
}

TEST(SceneIO, VersionOneLoadsWithoutHalos) {
    ReadReport r;
    const Scene s = sceneFromJson(R"({"format": "halo-studio-scene", "version": 1,
        "render": {"sampleDistance": 1.0}, "halos": []})", "v1.json", "", &r);
    EXPECT_TRUE(s.halos.empty());
    EXPECT_DOUBLE_EQ(s.render.sampleDistance, 1.0);
    ASSERT_EQ(r.warnings.size(), 1u);  // "halos" is not part of version 1
    EXPECT_NE(r.warnings[0].find("$.halos"), std::string::npos);
}

// Version 2 had halo widths in frame pixels: converted, such a scene is defined at its saved
// output size (the same look there, scaled at other sizes); an explicit value stays.
TEST(SceneIO, VersionTwoHaloWidthsAreAtItsSavedSize) {
    const std::string v2 = R"({"format": "halo-studio-scene", "version": 2, "output": {"width": 800, "height": 300},
        "haloSettings": {"N": 5}})";
    EXPECT_EQ(sceneFromJson(v2, "v2.json").haloSettings.referenceSize, 300);
    EXPECT_EQ(sceneFromJson(R"({"format": "halo-studio-scene", "version": 2})", "v2.json").haloSettings.referenceSize, 512);
    EXPECT_EQ(sceneFromJson(R"({"format": "halo-studio-scene", "version": 2, "haloSettings": {"referenceSize": 0}})", "v2.json")
                  .haloSettings.referenceSize, 0);
    const std::string v3 = R"({"format": "halo-studio-scene", "version": 3, "output": {"width": 800, "height": 300}})";
    EXPECT_EQ(sceneFromJson(v3, "v3.json").haloSettings.referenceSize, kDefaultReferenceSize);
    // Written back, the converted scene is the current version and keeps the converted size.
    const std::string again = sceneToJson(sceneFromJson(v2, "v2.json"));
    EXPECT_NE(again.find("\"version\": " + std::to_string(halo::kSceneVersion)), std::string::npos);
    EXPECT_EQ(sceneFromJson(again, "again.json").haloSettings.referenceSize, 300);
    EXPECT_EQ(presetFromJson(R"({"format": "halo-studio-halo-preset", "version": 1, "halos": [{}]})", "p.json")
                  .settings.referenceSize, kDefaultReferenceSize);
}

// Version 7 holds up to 16 halos (four groups of four); a version 6 scene with four halos reads
// as before, and the same halos written back come out as version 7; presets alike.
TEST(SceneIO, SixteenHalosRoundTrip) {
    Scene s;
    for (int j = 0; j < kMaxHalos; ++j) {
        HaloParams h;
        h.name = "halo " + std::to_string(j + 1);
        h.type = j % 2 ? HaloType::Occlusive : HaloType::Emissive;
        h.spread = 0.5 + 0.02 * j;
        h.enabled = j != 9;
        s.halos.push_back(h);
    }
    const Scene back = sceneFromJson(sceneToJson(s), "sixteen.json");
    EXPECT_EQ(back.halos, s.halos);
    EXPECT_EQ(back.activeHaloCount(), kMaxHalos - 1);
    const Scene v6 = sceneFromJson(R"({"format": "halo-studio-scene", "version": 6, "halos": [{}, {}, {}, {"name": "d"}]})", "v6.json");
    ASSERT_EQ(v6.halos.size(), 4u);
    EXPECT_EQ(v6.halos[3].name, "d");
    HaloPreset p;
    p.name = "many";
    p.halos = s.halos;
    EXPECT_EQ(presetFromJson(presetToJson(p), "many.json").halos, s.halos);
    EXPECT_THROW(presetFromJson(R"({"format": "halo-studio-halo-preset", "version": 4, "halos": [{}, {}, {}, {}, {}]})", "p4.json"),
                 InputError);
}

// Version 8 added colour volumes' settings: what their scalar values are made of, and whether
// their own colours replace the transfer function's; older files read with the defaults.
TEST(SceneIO, ColourVolumeSettingsRoundTrip) {
    Scene s;
    s.volume.builtin.clear();
    s.volume.path = "/data/cryosection";
    s.volume.colorScalar = ColorScalar::Red;
    s.render.volumeColors = false;
    const Scene back = sceneFromJson(sceneToJson(s), "colour.json");
    EXPECT_EQ(back.volume.colorScalar, ColorScalar::Red);
    EXPECT_FALSE(back.render.volumeColors);
    const Scene v7 = sceneFromJson(R"({"format": "halo-studio-scene", "version": 7})", "v7.json");
    EXPECT_EQ(v7.volume.colorScalar, ColorScalar::Luminance);
    EXPECT_TRUE(v7.render.volumeColors);
}

// Version 14 added volume.downsample (a file's volume loaded downsampled): an older file, or one
// without the key, reads 1; it round-trips; out of 1..16 is an error naming the field.
TEST(SceneIO, VolumeDownsample) {
    auto read = [](int version, const std::string& extra) {
        return sceneFromJson(R"({"format": "halo-studio-scene", "version": )" + std::to_string(version) +
                                 R"(, "volume": {"path": "head.nrrd")" + extra + "}}",
                             "d.json")
            .volume.downsample;
    };
    EXPECT_EQ(read(13, ""), 1);
    EXPECT_EQ(read(14, ""), 1);
    EXPECT_EQ(read(14, R"(, "downsample": 3)"), 3);
    Scene s;
    s.volume.builtin.clear();
    s.volume.path = "/data/head.nrrd";
    s.volume.downsample = 2;
    EXPECT_NE(sceneToJson(s).find("\"downsample\": 2"), std::string::npos) << sceneToJson(s);
    EXPECT_EQ(sceneFromJson(sceneToJson(s), "w.json").volume.downsample, 2);
    for (const char* bad : {R"(, "downsample": 0)", R"(, "downsample": 17)", R"(, "downsample": 1.5)"}) {
        try {
            read(14, bad);
            ADD_FAILURE() << bad << " accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("$.volume.downsample"), std::string::npos) << e.what();
        }
    }
}

// Version 15 added render.reconstruction (auto by default); an older file reads as linear, as it
// was rendered; anything but the three names is refused naming the field.
TEST(SceneIO, ReconstructionRoundTripsAndOlderFilesAreLinear) {
    Scene s;
    EXPECT_EQ(s.render.reconstruction, Reconstruction::Auto);
    for (Reconstruction r : {Reconstruction::Auto, Reconstruction::Linear, Reconstruction::CubicSlices, Reconstruction::Smooth}) {
        s.render.reconstruction = r;
        EXPECT_EQ(sceneFromJson(sceneToJson(s), "r.json").render.reconstruction, r);
    }
    EXPECT_EQ(sceneFromJson(R"({"format": "halo-studio-scene", "version": 13})", "v13.json").render.reconstruction,
              Reconstruction::Linear);
    EXPECT_EQ(sceneFromJson(R"({"format": "halo-studio-scene", "version": 14})", "v14.json").render.reconstruction,
              Reconstruction::Linear);
    EXPECT_EQ(sceneFromJson(R"({"format": "halo-studio-scene", "version": 15})", "v15.json").render.reconstruction,
              Reconstruction::Auto);
    try {
        sceneFromJson(R"({"format": "halo-studio-scene", "version": 15, "render": {"reconstruction": "cubic"}})", "bad.json");
        ADD_FAILURE() << "a bad reconstruction was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("$.render.reconstruction"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    }
}

// Version 9 added render.seedCrossings (on); an older file's seedSubsteps of 3, the default
// then, reads as 1 (the crossings find what the extra samples were for); other counts stay.
TEST(SceneIO, SeedCrossingsAndTheOldSubstepDefault) {
    auto read = [](int version, const std::string& render) {
        return sceneFromJson(R"({"format": "halo-studio-scene", "version": )" + std::to_string(version) +
                             R"(, "render": )" + render + "}", "c.json").render;
    };
    EXPECT_EQ(read(8, R"({"seedSubsteps": 3})").seedSubsteps, 1);
    EXPECT_TRUE(read(8, R"({"seedSubsteps": 3})").seedCrossings);
    EXPECT_EQ(read(8, R"({"seedSubsteps": 5})").seedSubsteps, 5);
    EXPECT_EQ(read(9, R"({"seedSubsteps": 3})").seedSubsteps, 3);
    EXPECT_FALSE(read(9, R"({"seedCrossings": false})").seedCrossings);
    Scene s;
    EXPECT_TRUE(s.render.seedCrossings);
    EXPECT_EQ(s.render.seedSubsteps, 1);
    s.render.seedCrossings = false;
    s.render.seedSubsteps = 3;
    const RenderSettings back = sceneFromJson(sceneToJson(s), "w.json").render;
    EXPECT_FALSE(back.seedCrossings);
    EXPECT_EQ(back.seedSubsteps, 3);
    EXPECT_THROW(read(9, R"({"seedCrossings": 2})"), InputError);
}

// Version 10 added render.surfaceSubsamples (1, none, when absent: the look older files had);
// version 11 made 4 the default (absent from a version 11 file: 4; from an older one, with or
// without a render block: still 1); out of 1..8 is an error naming the field.
TEST(SceneIO, SurfaceSubsamples) {
    auto readV = [](int version, const std::string& render) {
        return sceneFromJson(R"({"format": "halo-studio-scene", "version": )" + std::to_string(version) +
                                 R"(, "render": )" + render + "}",
                             "c.json")
            .render;
    };
    auto read = [&](const std::string& render) { return readV(10, render); };
    EXPECT_EQ(Scene().render.surfaceSubsamples, 4);
    EXPECT_EQ(read("{}").surfaceSubsamples, 1);
    EXPECT_EQ(readV(11, "{}").surfaceSubsamples, 4);
    EXPECT_EQ(readV(11, R"({"surfaceSubsamples": 1})").surfaceSubsamples, 1);
    EXPECT_EQ(sceneFromJson(R"({"format": "halo-studio-scene", "version": 9})", "o.json").render.surfaceSubsamples, 1);
    EXPECT_EQ(read(R"({"surfaceSubsamples": 4})").surfaceSubsamples, 4);
    Scene s;
    s.render.surfaceSubsamples = 6;
    EXPECT_EQ(sceneFromJson(sceneToJson(s), "w.json").render.surfaceSubsamples, 6);
    try {
        read(R"({"surfaceSubsamples": 9})");
        ADD_FAILURE() << "9 sub-samples accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("surfaceSubsamples"), std::string::npos) << e.what();
    }
}

// Scene version 12 (preset version 6): a halo without "alpha" has the exponent 1 on the gradient
// magnitude; older files without it keep the 0.125 they were made with.
TEST(SceneIO, AlphaDefaultByVersion) {
    auto sceneAlpha = [](int version, const std::string& halo) {
        return sceneFromJson(R"({"format": "halo-studio-scene", "version": )" + std::to_string(version) +
                                 R"(, "halos": [)" + halo + "]}",
                             "a.json")
            .halos.at(0)
            .alpha;
    };
    auto presetAlpha = [](int version, const std::string& halo) {
        return presetFromJson(R"({"format": "halo-studio-halo-preset", "version": )" + std::to_string(version) +
                                  R"(, "halos": [)" + halo + "]}",
                              "p.json")
            .halos.at(0)
            .alpha;
    };
    EXPECT_EQ(HaloParams().alpha, 1.0);
    EXPECT_EQ(sceneAlpha(12, "{}"), 1.0);
    EXPECT_EQ(sceneAlpha(11, "{}"), 0.125);
    EXPECT_EQ(sceneAlpha(3, "{}"), 0.125);
    EXPECT_EQ(sceneAlpha(11, R"({"alpha": 2})"), 2.0);
    EXPECT_EQ(presetAlpha(6, "{}"), 1.0);
    EXPECT_EQ(presetAlpha(5, "{}"), 0.125);
    Scene s;
    s.halos.emplace_back();
    s.halos[0].alpha = 0.125;
    EXPECT_EQ(sceneFromJson(sceneToJson(s), "w.json").halos.at(0).alpha, 0.125);
}

// Version 5 added render.gradientSmoothing: "auto" or a sigma in mm; older files read as auto.
TEST(SceneIO, GradientSmoothingAutoOrMillimetres) {
    auto read = [](const std::string& render) {
        return sceneFromJson(R"({"format": "halo-studio-scene", "version": 5, "render": )" + render + "}", "g.json")
            .render.gradientSmoothing;
    };
    EXPECT_EQ(read(R"({"gradientSmoothing": "auto"})"), kAutoGradientSmoothing);
    EXPECT_EQ(read(R"({"gradientSmoothing": 0})"), 0.0);
    EXPECT_EQ(read(R"({"gradientSmoothing": 2.5})"), 2.5);
    EXPECT_EQ(sceneFromJson(minimal(4), "v4.json").render.gradientSmoothing, kAutoGradientSmoothing);
    Scene s;
    EXPECT_NE(sceneToJson(s).find(R"("gradientSmoothing": "auto")"), std::string::npos);
    s.render.gradientSmoothing = 0;
    EXPECT_EQ(sceneFromJson(sceneToJson(s), "w.json").render.gradientSmoothing, 0.0);
}

TEST(SceneIO, UnknownKeysAreReported) {
    ReadReport r;
    sceneFromJson(R"({"format": "halo-studio-scene", "version": 2, "camera": {"zoom": 2}, "extra": 1})", "u.json", "", &r);
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_NE(r.warnings[0].find("$.camera.zoom"), std::string::npos);
    EXPECT_NE(r.warnings[1].find("$.extra"), std::string::npos);
}

struct Bad { const char* name; std::string text; const char* expect; };

class BadScene : public ::testing::TestWithParam<Bad> {};

TEST_P(BadScene, RejectedWithPath) {
    const std::string e = errorOf(GetParam().text);
    ASSERT_FALSE(e.empty()) << "accepted";
    EXPECT_NE(e.find("test.json"), std::string::npos) << e;
    EXPECT_NE(e.find(GetParam().expect), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(Files, BadScene, ::testing::Values(
    Bad{"truncated", R"({"format": "halo-studio-scene", "version": 2, "render": {)", "not valid JSON"},
    Bad{"notObject", "[1, 2]", "expected an object"},
    Bad{"noFormat", R"({"version": 2})", "$.format"},
    Bad{"wrongFormat", R"({"format": "something-else", "version": 2})", "$.format"},
    Bad{"noVersion", R"({"format": "halo-studio-scene"})", "$.version"},
    Bad{"futureVersion", R"({"format": "halo-studio-scene", "version": 99})", "newer"},
    Bad{"versionString", R"({"format": "halo-studio-scene", "version": "2"})", "$.version"},
    Bad{"sampleDistanceType", R"({"format": "halo-studio-scene", "version": 2, "render": {"sampleDistance": "fine"}})", "$.render.sampleDistance"},
    Bad{"sampleDistanceRange", R"({"format": "halo-studio-scene", "version": 2, "render": {"sampleDistance": -1}})", "$.render.sampleDistance"},
    Bad{"smoothingWord", R"({"format": "halo-studio-scene", "version": 5, "render": {"gradientSmoothing": "strong"}})", "$.render.gradientSmoothing"},
    Bad{"smoothingRange", R"({"format": "halo-studio-scene", "version": 5, "render": {"gradientSmoothing": -2}})", "$.render.gradientSmoothing"},
    Bad{"widthZero", R"({"format": "halo-studio-scene", "version": 2, "output": {"width": 0}})", "$.output.width"},
    Bad{"widthFloat", R"({"format": "halo-studio-scene", "version": 2, "output": {"width": 12.5}})", "$.output.width"},
    Bad{"colourRange", R"({"format": "halo-studio-scene", "version": 2, "transferFunction": {"points": [{"pos": 0.5, "rgba": [1, 2, 0, 1]}]}})", "$.transferFunction.points[0].rgba[1]"},
    Bad{"colourLength", R"({"format": "halo-studio-scene", "version": 2, "transferFunction": {"points": [{"pos": 0.5, "rgba": [1, 0, 1]}]}})", "rgba"},
    Bad{"emptyTf", R"({"format": "halo-studio-scene", "version": 2, "transferFunction": {"points": []}})", "$.transferFunction.points"},
    Bad{"projection", R"({"format": "halo-studio-scene", "version": 2, "camera": {"projection": "fisheye"}})", "$.camera.projection"},
    Bad{"zeroQuaternion", R"({"format": "halo-studio-scene", "version": 2, "camera": {"rotation": [0, 0, 0, 0]}})", "$.camera.rotation"},
    Bad{"view", R"({"format": "halo-studio-scene", "version": 2, "camera": {"view": "sideways"}})", "$.camera.view"},
    Bad{"tooManyHalos", R"({"format": "halo-studio-scene", "version": 7, "halos": [{}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}]})", "$.halos"},
    Bad{"fiveHalosInVersion6", R"({"format": "halo-studio-scene", "version": 6, "halos": [{}, {}, {}, {}, {}]})", "$.halos"},
    Bad{"colorScalar", R"({"format": "halo-studio-scene", "version": 8, "volume": {"path": "x", "colorScalar": "alpha"}})", "$.volume.colorScalar"},
    Bad{"haloType", R"({"format": "halo-studio-scene", "version": 2, "halos": [{"type": "glowing"}]})", "$.halos[0].type"},
    Bad{"spreadRange", R"({"format": "halo-studio-scene", "version": 2, "halos": [{}, {"spread": 1.5}]})", "$.halos[1].spread"},
    Bad{"gradientScale", R"({"format": "halo-studio-scene", "version": 2, "halos": [{"gradientScale": "big"}]})", "$.halos[0].gradientScale"},
    Bad{"passes", R"({"format": "halo-studio-scene", "version": 2, "haloSettings": {"N": 40}})", "$.haloSettings.N"},
    Bad{"fadeOrder", R"({"format": "halo-studio-scene", "version": 6, "halos": [{"depthFade": {"near": 0.8, "far": 0.2}}]})", "$.halos[0].depthFade.far"},
    Bad{"fadeStrength", R"({"format": "halo-studio-scene", "version": 6, "halos": [{"depthFade": {"farStrength": 2}}]})", "$.halos[0].depthFade.farStrength"},
    Bad{"fadeColour", R"({"format": "halo-studio-scene", "version": 6, "halos": [{"depthFade": {"farColor": [0, 1]}}]})", "$.halos[0].depthFade.farColor"},
    Bad{"volumeBoth", R"({"format": "halo-studio-scene", "version": 2, "volume": {"path": "a.nrrd", "builtin": "demo"}})", "$.volume"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SceneIO, FailedReadLeavesSceneUntouched) {
    Scene s;
    s.width = 123;
    const Scene before = s;
    try {
        s = sceneFromJson(R"({"format": "halo-studio-scene", "version": 2, "output": {"width": 640, "height": -1}})", "x.json");
    } catch (const InputError&) {}
    EXPECT_EQ(s, before);
}

TEST(SceneIO, AtomicWriteAndRelativeVolumePath) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "halo_scene_io_test";
    fs::create_directories(dir / "data");
    Scene s;
    s.volume.builtin.clear();
    s.volume.path = (dir / "data" / "head.nrrd").string();
    writeSceneFile((dir / "a.json").string(), s);
    const std::string text = readTextFile((dir / "a.json").string());
    EXPECT_NE(text.find("\"data/head.nrrd\""), std::string::npos) << text;
    const Scene back = readSceneFile((dir / "a.json").string());
    EXPECT_EQ(fs::path(back.volume.path), (dir / "data" / "head.nrrd"));
    for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos);
    fs::remove_all(dir);
}

TEST(Presets, BuiltinsLoadAndApply) {
    const auto names = builtinPresetNames();
    for (const char* n : {"dark-depth-halo", "white-contour", "cyan-glow", "directional-shadow", "focus-highlight", "cartoon"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    for (const auto& n : names) {
        const HaloPreset p = builtinPreset(n);
        EXPECT_GE(p.halos.size(), 1u);
        EXPECT_LE(p.halos.size(), std::size_t(kMaxHalos));
        Scene s;
        applyPreset(s, p);
        EXPECT_EQ(s.halos, p.halos);
        const HaloPreset back = presetFromJson(presetToJson(p), "mem");
        EXPECT_EQ(back.halos, p.halos);
    }
    EXPECT_FALSE(builtinPreset("cartoon").shading);
    EXPECT_THROW(builtinPreset("nope"), InputError);
}

TEST(Presets, BadPresetRejected) {
    EXPECT_THROW(presetFromJson(R"({"format": "halo-studio-halo-preset", "version": 1, "halos": []})", "p.json"), InputError);
    EXPECT_THROW(presetFromJson(R"({"format": "halo-studio-scene", "version": 1, "halos": [{}]})", "p.json"), InputError);
}

} // namespace

namespace {
Volume hounsfieldPhantom(const char* modality, double offset) {
    Volume v({16, 16, 16}, VoxelType::Int16, {1, 1, 1});
    for (int k = 0; k < 16; ++k)
        for (int j = 0; j < 16; ++j)
            for (int i = 0; i < 16; ++i)
                v.setValue(i, j, k, offset + (k < 8 ? -1000.0 : k < 12 ? 40.0 : k < 15 ? 800.0 : 1500.0));
    v.setValue(0, 0, 0, offset - 1024);
    v.modality = modality;
    v.updateStatistics();
    return v;
}
} // namespace

// A CT in Hounsfield units gets a transfer function set in HU: air clear, soft tissue a faint
// veil, bone opaque. Without HU values (or not a CT) the histogram's function applies.
TEST(Scenes, HounsfieldTransferFunctionForCt) {
    const Volume ct = hounsfieldPhantom("CT", 0);
    ASSERT_TRUE(holdsHounsfieldUnits(ct));
    const ColorRamp tf = defaultTransferFunction(ct);
    EXPECT_EQ(tf.evaluate(ct.normalized(-1000)).a, 0.0);
    EXPECT_GT(tf.evaluate(ct.normalized(-40)).a, 0.0);
    EXPECT_LT(tf.evaluate(ct.normalized(40)).a, 0.05);
    EXPECT_GT(tf.evaluate(ct.normalized(800)).a, 0.5);
    EXPECT_GT(tf.evaluate(ct.normalized(1500)).a, 0.9);
    EXPECT_FALSE(holdsHounsfieldUnits(hounsfieldPhantom("MR", 0)));
    EXPECT_FALSE(holdsHounsfieldUnits(hounsfieldPhantom("CT", 1024)));  // stored values, not HU
    EXPECT_NE(defaultTransferFunction(hounsfieldPhantom("MR", 0)), tf);
}

// An MR (modality MR, or a NIfTI / MetaImage file without one and without negative values) gets
// its object's surface opaque at Otsu's split of background and object: the background and its
// noise clear, the tissue behind the surface hidden. Other scans keep the histogram's bands.
TEST(Scenes, MrTransferFunctionMakesTheSurfaceOpaque) {
    Volume mr({24, 24, 24}, VoxelType::UInt8, {1, 1, 1});
    for (int k = 0; k < 24; ++k)
        for (int j = 0; j < 24; ++j)
            for (int i = 0; i < 24; ++i) {
                const double r = glm::length(glm::dvec3(i, j, k) - glm::dvec3(11.5));
                const double noise = double((i * 7 + j * 13 + k * 5) % 9);  // air noise 0..8
                mr.setValue(i, j, k, r < 9 ? 120 + noise : noise);
            }
    mr.setValue(0, 0, 0, 200);  // the range ends above the tissue
    mr.updateStatistics();
    mr.modality = "MR";
    ASSERT_TRUE(looksLikeMr(mr));
    const ColorRamp tf = defaultTransferFunction(mr);
    EXPECT_EQ(tf.evaluate(mr.normalized(8)).a, 0.0) << "the background's noise must stay clear";
    EXPECT_GT(tf.evaluate(mr.normalized(120)).a, 0.8) << "the object's surface must be opaque";
    Volume nifti = mr;
    nifti.modality.clear();
    nifti.source = "/data/ch2.nii.gz";
    EXPECT_TRUE(looksLikeMr(nifti));
    nifti.source = "/data/walnut.vvd";
    EXPECT_FALSE(looksLikeMr(nifti));
    EXPECT_FALSE(looksLikeMr(hounsfieldPhantom("CT", 0)));
    Volume ctNifti = hounsfieldPhantom("", 0);
    ctNifti.source = "/data/ct.nii";
    EXPECT_FALSE(looksLikeMr(ctNifti)) << "Hounsfield units in a NIfTI: a CT";
}

// A path relative to the working directory (as a command line gives it) is written relative to
// the scene file's folder, so the scene read back names the same file from any folder; and the
// annotations (scene version 13) round-trip.
TEST(SceneIO, RelativePathsAndAnnotationsSurviveASaveInAnotherFolder) {
    namespace fs = std::filesystem;
    const fs::path work = fs::temp_directory_path() / ("halo_scene_paths_" + std::to_string(::getpid()));
    fs::create_directories(work / "data");
    fs::create_directories(work / "figures" / "a");
    std::ofstream(work / "data" / "scan.nrrd") << "x";
    const fs::path cwd = fs::current_path();
    fs::current_path(work);
    halo::Scene s;
    s.volume.builtin.clear();
    s.volume.path = "data/scan.nrrd";  // relative to the working directory
    s.annotations.scaleBarMm = 25;
    s.annotations.scaleBarCorner = halo::FigureCorner::TopLeft;
    s.annotations.orientationLetters = true;
    halo::Callout c;
    c.name = "Hippocampus_L";
    c.value = 37;
    c.anchored = true;
    c.anchor = {1.5, -2, 3};
    s.annotations.callouts = {c};
    halo::writeSceneFile("figures/a/scene.json", s);
    fs::current_path(cwd);
    const halo::Scene r = halo::readSceneFile((work / "figures" / "a" / "scene.json").string());
    EXPECT_EQ(fs::weakly_canonical(r.volume.path), fs::weakly_canonical(work / "data" / "scan.nrrd")) << r.volume.path;
    EXPECT_TRUE(r.annotations == s.annotations);
    fs::remove_all(work);
}

// Applying a template is complete: every pair of built-in templates, A then B, gives exactly the
// scene B gives on its own (Cartoon's shading off, an atlas template's label styles, do not stay).
// On a scene of ours and on scenes whose transfer function was imported (with shading off, on,
// and none, as ParaView's maps): A then B gives what B gives on the same scene.
TEST(SceneIO, TemplatesAppliedInAnyOrderLeaveNothingBehind) {
    const std::vector<std::string> names = halo::builtinPresetNames();
    ASSERT_GE(names.size(), 2u);
    halo::Scene plain;
    plain.labels.path = "atlas.nii.gz";  // a scene with a label map, where the atlas templates apply
    std::vector<halo::Scene> bases(4, plain);
    bases[1].transferFunctionImport = {"CT-Bone", "presets.xml", false};
    bases[1].render.shading = false;
    bases[2].transferFunctionImport = {"CT-Muscle", "presets.xml", true};
    bases[3].transferFunctionImport = {"Cool to Warm", "cool.json", std::nullopt};
    int pairs = 0;
    for (const halo::Scene& base : bases)
        for (const auto& a : names)
            for (const auto& b : names) {
                halo::Scene ab = base, onlyB = base;
                halo::applyPreset(ab, halo::builtinPreset(a));
                halo::applyPreset(ab, halo::builtinPreset(b));
                halo::applyPreset(onlyB, halo::builtinPreset(b));
                EXPECT_TRUE(ab == onlyB) << a << " then " << b << " on " << base.transferFunctionImport.name;
                ++pairs;
            }
    EXPECT_EQ(pairs, int(bases.size() * names.size() * names.size()));
    // The pairs can tell: Cartoon turns shading off and the next template turns it on again.
    halo::Scene s = plain;
    halo::applyPreset(s, halo::builtinPreset("cartoon"));
    EXPECT_FALSE(s.render.shading);
    halo::applyPreset(s, halo::builtinPreset("dark-depth-halo"));
    EXPECT_TRUE(s.render.shading);
}
