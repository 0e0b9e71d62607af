// Turntables (halo/Animation.h, halo/TurntableRender.h): the poses, frame patterns, a frame
// against the still of its pose (equal to the 8-bit quantum), the MP4 read back through the
// FFmpeg libraries (frame count, size, codec, metadata, first frame against the still), and the
// frame-to-frame change of a slow turntable with halos against the same without halos (flicker).
#include "TestUtil.h"

#include "halo/Animation.h"
#include "halo/Error.h"
#include "halo/SceneIO.h"
#include "halo/TurntableRender.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace halo;
namespace fs = std::filesystem;

namespace {

std::shared_ptr<Volume> demo() {
    static auto v = std::make_shared<Volume>(makeDemoVolume(48));
    return v;
}

Scene demoScene(int w, int h) {
    Scene s = test::sceneFor(*demo(), w, h);
    test::applyTemplate(s, "depth-and-contour");
    return s;
}

// Mean over pixels and RGB channels of |a - b|.
double meanChange(const Image& a, const Image& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4)
        for (int k = 0; k < 3; ++k) sum += std::abs(double(a.pixels[i + k]) - double(b.pixels[i + k]));
    return sum / double(a.pixels.size() / 4 * 3);
}

TEST(Turntable, PosesTurnAboutTheAxisThroughTheTarget) {
    Scene s = demoScene(32, 32);
    s.camera.target = {3, -2, 5};
    Turntable t;
    t.frames = 8;
    t.axis = "S";
    EXPECT_EQ(turntableFrame(s, t, 0).camera, s.camera);
    const Scene quarter = turntableFrame(s, t, 2);  // 90 degrees about +z
    EXPECT_EQ(quarter.camera.target, s.camera.target);
    const glm::dvec3 d0 = s.camera.rotation * glm::dvec3(0, 0, 1), d1 = quarter.camera.rotation * glm::dvec3(0, 0, 1);
    const glm::dvec3 expect(-d0.y, d0.x, d0.z);  // d0 turned by +90 degrees about z
    EXPECT_LT(glm::length(d1 - expect), 1e-9);
    // The whole turn comes back to the start; "up" turns about the view's up, which stays.
    const Scene full = turntableFrame(s, t, 8);
    EXPECT_LT(glm::length(full.camera.rotation * glm::dvec3(0, 0, 1) - d0), 1e-9);
    t.axis = "up";
    const glm::dvec3 up0 = s.camera.rotation * glm::dvec3(0, 1, 0);
    EXPECT_LT(glm::length(turntableFrame(s, t, 3).camera.rotation * glm::dvec3(0, 1, 0) - up0), 1e-9);
    t.axis = "Q";
    EXPECT_THROW(validateTurntable(t), InputError);
    t.axis = "up";
    t.frames = 0;
    EXPECT_THROW(validateTurntable(t), InputError);
}

TEST(Turntable, FramePatterns) {
    EXPECT_TRUE(isFramePattern("frames/ct_%04d.png"));
    EXPECT_TRUE(isFramePattern("f%d.exr"));
    EXPECT_FALSE(isFramePattern("f.png"));
    EXPECT_FALSE(isFramePattern("f_%d_%d.png"));
    EXPECT_FALSE(isFramePattern("f_%s.png"));
    EXPECT_FALSE(isFramePattern("f_%04d.mp4"));
    EXPECT_EQ(framePath("frames/ct_%04d.png", 7), "frames/ct_0007.png");
    EXPECT_EQ(framePath("f%d.png", 12), "f12.png");
}

// Each frame of the sequence carries its scene; rendered again as a still, it is the same image.
TEST(Turntable, FrameEqualsTheStillOfItsPose) {
    const fs::path dir = test::outputDir("turntable_frames");
    Scene s = demoScene(48, 40);
    Turntable t;
    t.frames = 3;
    t.degrees = 90;
    test::renderer().setVolume(demo());
    TurntableOutput out;
    out.path = (dir / "f_%02d.png").string();
    int calls = 0;
    out.progress = [&](int done, int n) { EXPECT_EQ(n, 3); calls = done; return true; };
    renderTurntable(test::renderer(), s, t, out);
    EXPECT_EQ(calls, 3);
    std::string json;
    const Image frame = readImage((dir / "f_02.png").string(), &json);
    ASSERT_FALSE(json.empty());
    const Scene pose = sceneFromJson(json, "f_02.png");
    EXPECT_EQ(pose.camera, turntableFrame(s, t, 2).camera);
    test::renderer().render(pose, pose.width, pose.height);
    const Image still = test::renderer().readImage();
    writeImage((dir / "still.png").string(), still);
    const ImageDifference d = compareImages(frame, readImage((dir / "still.png").string()));
    std::printf("[metric] frame 2 vs still: max %.6f\n", d.maxAbs);
    EXPECT_EQ(d.maxAbs, 0.0) << "images in " << dir;
    // Frames differ from each other: the camera did turn.
    EXPECT_GT(compareImages(readImage((dir / "f_00.png").string()), frame).rmse, 0.01);
}

TEST(Turntable, Mp4HasTheFramesSizeAndScene) {
    const fs::path dir = test::outputDir("turntable_mp4");
    Scene s = demoScene(64, 48);
    Turntable t;
    t.frames = 8;
    t.fps = 12;
    test::renderer().setVolume(demo());
    TurntableOutput out;
    out.path = (dir / "turn.mp4").string();
    renderTurntable(test::renderer(), s, t, out);
    const VideoInfo info = readVideoInfo(out.path, true);
    EXPECT_EQ(info.frames, 8);
    EXPECT_EQ(info.width, 64);
    EXPECT_EQ(info.height, 48);
    EXPECT_EQ(info.codec, "h264");
    EXPECT_NE(info.comment.find("\"turntable\""), std::string::npos);
    EXPECT_NE(info.comment.find("halo-studio-scene"), std::string::npos);
    // The first frame against the still of frame 0, both over the scene's opaque background:
    // what H.264 at CRF 18 and 4:2:0 chroma lose.
    test::renderer().render(s, s.width, s.height);
    const ImageDifference d = compareImages(overBackground(test::renderer().readImage(), {1, 1, 1}), info.firstFrame);
    std::printf("[metric] mp4 frame 0 vs still: rmse %.4f\n", d.rmse);
    EXPECT_LT(d.rmse, 0.04);
    // Short clips keep every frame (each packet lasts a frame, or the MP4's edit list ends early
    // and the last frame is dropped: a 1-frame video once decoded to none).
    for (const int n : {1, 3}) {
        Turntable shortTurn = t;
        shortTurn.frames = n;
        out.path = (dir / ("short" + std::to_string(n) + ".mp4")).string();
        renderTurntable(test::renderer(), s, shortTurn, out);
        EXPECT_EQ(readVideoInfo(out.path).frames, n);
    }
    // Nothing is left behind by a video that cannot be made.
    s.width = 63;
    out.path = (dir / "odd.mp4").string();
    try {
        renderTurntable(test::renderer(), s, t, out);
        ADD_FAILURE() << "an odd width was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("even width and height"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out.path));
}

// A slow turntable (1 degree a frame): frame-to-frame change with halos against the same scene
// without them. Motion changes every frame about equally, so the first temporal difference grows
// with what there is to see (halos add edges); flicker (halos that come and go between poses)
// shows in the second temporal difference |f(i+1) - 2 f(i) + f(i-1)|, which smooth motion keeps
// small. Both grow with the edges there are to see, so the bound is on their ratio (second over
// first), against the no-halo scene's: more halo that moves smoothly keeps the ratio, halos that
// come and go raise it. The volume itself shimmers (its view-aligned slices fall elsewhere in
// every pose); the seeds, taken on those slices, shimmer with it. Measured (demo 48^3, 96^2,
// 1 degree a frame, 2026-12-17), ratio over the no-halo scene's 1.43: with the seed crossings
// dark-depth-halo 1.01x, cyan-glow 1.01x, depth-and-contour 1.06x, white-contour 1.07x (its M = 2;
// 1.04x at M = 4; depth-and-contour at M = 2 rose to 1.19x, so it keeps M = 4); with
// three seed samples a slice and no crossings (the defaults before) 1.16x, 1.10x, 1.18x, 1.02x
// (the crossings find more of the contours, so the halos change more between frames, but
// smoothly: the second difference of depth-and-contour rose 1.24x, the first 1.38x). Bound 1.12x.
// The mean first and second temporal differences over 7 frames of a turntable.
struct TemporalChange { double first = 0, second = 0; };
TemporalChange temporalChange(const Scene& s, const Turntable& t) {
    std::vector<Image> f;
    for (int i = 0; i < 7; ++i) {
        const Scene pose = turntableFrame(s, t, i);
        test::renderer().render(pose, pose.width, pose.height);
        f.push_back(test::renderer().readImage());
    }
    TemporalChange c;
    for (std::size_t i = 1; i < f.size(); ++i) c.first += meanChange(f[i - 1], f[i]) / double(f.size() - 1);
    for (std::size_t i = 1; i + 1 < f.size(); ++i) {
        double sum = 0;
        for (std::size_t p = 0; p < f[i].pixels.size(); p += 4)
            for (int k = 0; k < 3; ++k)
                sum += std::abs(double(f[i + 1].pixels[p + k]) - 2.0 * f[i].pixels[p + k] + f[i - 1].pixels[p + k]);
        c.second += sum / double(f[i].pixels.size() / 4 * 3) / double(f.size() - 2);
    }
    return c;
}

TEST(Turntable, HalosDoNotFlicker) {
    Turntable t;
    t.frames = 360;
    t.axis = "S";
    test::renderer().setVolume(demo());
    // The templates leave the transfer function and the background alone: one no-halo scene.
    // Without surface sub-samples: they smooth the colour's own sampling (the yardstick), not
    // the halos' (whose seeds stay at the slice samples), and the bound was set against it.
    Scene base = test::sceneFor(*demo(), 96, 96);
    base.render.surfaceSubsamples = 1;
    const TemporalChange p = temporalChange(base, t);
    EXPECT_GT(p.first, 0.0);
    for (const std::string tpl : {"dark-depth-halo", "cyan-glow", "depth-and-contour", "white-contour"}) {
        Scene halos = base;
        test::applyTemplate(halos, tpl);
        Scene plain = halos;
        plain.halos.clear();
        ASSERT_EQ(plain.transferFunction, base.transferFunction) << tpl;
        ASSERT_EQ(plain.render, base.render) << tpl;
        const TemporalChange h = temporalChange(halos, t);
        std::printf("[metric] %s turntable 1 deg/frame: change a frame %.5f without halos, %.5f with; second "
                    "difference %.5f without, %.5f with (%.2fx)\n", tpl.c_str(), p.first, h.first, p.second, h.second,
                    h.second / p.second);
        const double ratio = (h.second / h.first) / (p.second / p.first);
        std::printf("[metric] %s: second over first difference %.3fx the no-halo scene's\n", tpl.c_str(), ratio);
        EXPECT_LT(ratio, 1.12) << tpl;
    }
}

// Sweeps: frame 0 takes `from`, the last frame `to`, linear in between; the focus point turns the
// focus region on. Nothing but the swept setting changes.
TEST(Animation, SweepsRunFromFirstToLastFrame) {
    Scene s = demoScene(32, 32);
    ASSERT_GE(s.halos.size(), 2u);
    Turntable t;
    t.frames = 5;
    t.degrees = 0;
    t.sweeps = {HaloSweep{0, "opacity", {0, 0, 0}, {2, 0, 0}},
                HaloSweep{1, "focusPoint", {-20, 0, 0}, {20, 10, 0}},
                HaloSweep{1, "focusRadius", {10, 0, 0}, {30, 0, 0}}};
    validateAnimation(t, s);
    EXPECT_DOUBLE_EQ(turntableFrame(s, t, 0).halos[0].opacityScale, 0.0);
    EXPECT_DOUBLE_EQ(turntableFrame(s, t, 4).halos[0].opacityScale, 2.0);
    const Scene mid = turntableFrame(s, t, 1);
    EXPECT_DOUBLE_EQ(mid.halos[0].opacityScale, 0.5);
    EXPECT_TRUE(mid.halos[1].focus.enabled);
    EXPECT_LT(glm::length(mid.halos[1].focus.point - glm::dvec3(-10, 2.5, 0)), 1e-12);
    EXPECT_DOUBLE_EQ(mid.halos[1].focus.radius, 15.0);
    EXPECT_EQ(mid.camera, s.camera);
    Scene rest = mid;
    rest.halos = s.halos;
    EXPECT_EQ(rest, s);
    // Errors name the sweep: a halo the scene lacks, a value out of range, an unknown parameter.
    auto message = [&](Turntable bad) {
        try { validateAnimation(bad, s); } catch (const InputError& e) { return std::string(e.what()); }
        return std::string();
    };
    Turntable bad = t;
    bad.sweeps[1].halo = 9;
    EXPECT_NE(message(bad).find("sweep 2: halo 10 does not exist"), std::string::npos) << message(bad);
    bad = t;
    bad.sweeps[0].to.x = -1;
    EXPECT_NE(message(bad).find("sweep 1: opacity"), std::string::npos) << message(bad);
    bad = t;
    bad.sweeps[2].parameter = "colour";
    EXPECT_NE(message(bad).find("sweep 3: parameter 'colour'"), std::string::npos) << message(bad);
}

// Keyframes: at each key the key's camera; between two keys the rotation slerped (halfway: half
// the angle), the target moved linearly, the zoom geometric; before the first and after the
// last key the end keys hold.
TEST(Animation, KeyframesInterpolateTheCamera) {
    Scene s = demoScene(32, 32);
    Camera a = s.camera, b = s.camera;
    b.rotation = glm::normalize(glm::angleAxis(glm::radians(80.0), glm::dvec3(0, 0, 1)) * a.rotation);
    b.target = a.target + glm::dvec3(10, 0, -4);
    b.orthoHeight = a.orthoHeight / 4;
    Turntable t;
    t.frames = 12;
    t.keys = {CameraKey{2, a, ""}, CameraKey{10, b, ""}};
    validateAnimation(t, s);
    EXPECT_EQ(turntableFrame(s, t, 0).camera, a);
    EXPECT_EQ(turntableFrame(s, t, 2).camera, a);
    EXPECT_EQ(turntableFrame(s, t, 10).camera, b);
    EXPECT_EQ(turntableFrame(s, t, 11).camera, b);
    const Camera m = turntableFrame(s, t, 6).camera;
    const glm::dquat half = glm::normalize(glm::angleAxis(glm::radians(40.0), glm::dvec3(0, 0, 1)) * a.rotation);
    EXPECT_LT(std::abs(std::abs(glm::dot(m.rotation, half)) - 1.0), 1e-12);
    EXPECT_LT(glm::length(m.target - (a.target + glm::dvec3(5, 0, -2))), 1e-12);
    EXPECT_NEAR(m.orthoHeight, a.orthoHeight / 2, 1e-9);
    // Keys out of order, outside the frames, or of two projections are refused, naming the key.
    Turntable bad = t;
    bad.keys[1].frame = 1;
    EXPECT_THROW(validateAnimation(bad, s), InputError);
    bad = t;
    bad.keys[1].frame = 12;
    EXPECT_THROW(validateAnimation(bad, s), InputError);
    bad = t;
    bad.keys[1].camera.projection = Projection::Perspective;
    try {
        validateAnimation(bad, s);
        ADD_FAILURE() << "two projections accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("key 2"), std::string::npos) << e.what();
    }
    // A key at a standard view takes the scene's camera there.
    Turntable views = t;
    views.keys[1].view = "left";
    resolveKeyViews(views, s, *demo());
    Camera left = s.camera;
    left.setStandardView(StandardView::Left, demo()->extent(), sceneAxes(s, *demo()));
    EXPECT_EQ(views.keys[1].camera, left);
    EXPECT_TRUE(views.keys[1].view.empty());
}

// The animation file: what turntableJson writes reads back the same; bad fields are named by
// their JSON path.
TEST(Animation, FileRoundTripAndErrors) {
    Scene s = demoScene(32, 32);
    Turntable t;
    t.frames = 24;
    t.fps = 12;
    t.axis = "S";
    t.sweeps = {HaloSweep{1, "focusPoint", {-20, 0, 0}, {20, 10, 0}}, HaloSweep{0, "spread", {0.5, 0, 0}, {0.9, 0, 0}}};
    Camera b = s.camera;
    b.target = {1, 2, 3};
    t.keys = {CameraKey{0, s.camera, ""}, CameraKey{12, Camera{}, "left"}, CameraKey{23, b, ""}};
    const Turntable back = animationFromJson(turntableJson(t), "anim.json");
    EXPECT_EQ(back.frames, 24);
    EXPECT_EQ(back.fps, 12);
    EXPECT_EQ(back.sweeps, t.sweeps);
    ASSERT_EQ(back.keys.size(), 3u);
    EXPECT_EQ(back.keys[1].view, "left");
    EXPECT_EQ(back.keys[2].camera.target, b.target);
    EXPECT_LT(std::abs(std::abs(glm::dot(back.keys[0].camera.rotation, s.camera.rotation)) - 1.0), 1e-12);
    auto message = [](const std::string& text) {
        try { animationFromJson(text, "anim.json"); } catch (const InputError& e) { return std::string(e.what()); }
        return std::string();
    };
    const std::string head = R"({"format": "halo-studio-animation", "version": 1, "turntable": )";
    EXPECT_NE(message(head + R"({"frames": 10, "sweeps": [{"halo": 1, "parameter": "opacity", "from": 0, "to": -2}]}})")
                  .find("anim.json: $.turntable.sweeps[0].to"), std::string::npos);
    EXPECT_NE(message(head + R"({"frames": 10, "keys": [{"frame": 4, "view": "left"}, {"frame": 2, "view": "right"}]}})")
                  .find("$.turntable.keys[1].frame"), std::string::npos);
    EXPECT_NE(message(head + R"({"frames": 10, "keys": [{"frame": 12, "view": "left"}]}})").find("$.turntable.keys[0].frame"),
              std::string::npos);
    EXPECT_NE(message(head + R"({"frames": 10, "keys": [{"frame": 1}]}})").find("needs a \"camera\" or a \"view\""),
              std::string::npos);
    EXPECT_NE(message(head + R"({"frames": 10, "keys": [{"frame": 1, "camera": {"rotation": [0, 0, 0, 0]}}]}})")
                  .find("$.turntable.keys[0].camera.rotation"), std::string::npos);
    EXPECT_NE(message(R"({"format": "halo-studio-animation", "version": 9})").find("newer"), std::string::npos);
    EXPECT_NE(message(R"({"format": "halo-studio-scene", "version": 1})").find("$.format"), std::string::npos);
}

// A frame of a swept, keyframed animation is the still of its scene, as a turntable's is.
TEST(Animation, SweptKeyframedFrameEqualsItsStill) {
    const fs::path dir = test::outputDir("animation_frames");
    Scene s = demoScene(48, 40);
    Camera b = s.camera;
    b.orbit(60, 20);
    b.zoom(1.5);
    Turntable t;
    t.frames = 3;
    t.keys = {CameraKey{0, s.camera, ""}, CameraKey{2, b, ""}};
    t.sweeps = {HaloSweep{0, "opacity", {0.2, 0, 0}, {1.5, 0, 0}}};
    test::renderer().setVolume(demo());
    TurntableOutput out;
    out.path = (dir / "a_%02d.png").string();
    renderTurntable(test::renderer(), s, t, out);
    std::string json;
    const Image frame = readImage((dir / "a_01.png").string(), &json);
    const Scene pose = sceneFromJson(json, "a_01.png");
    EXPECT_EQ(pose.halos, turntableFrame(s, t, 1).halos);
    test::renderer().render(turntableFrame(s, t, 1), s.width, s.height);
    writeImage((dir / "still.png").string(), test::renderer().readImage());
    EXPECT_EQ(compareImages(frame, readImage((dir / "still.png").string())).maxAbs, 0.0) << "images in " << dir;
    EXPECT_GT(compareImages(readImage((dir / "a_00.png").string()), frame).rmse, 0.01);
}

} // namespace
