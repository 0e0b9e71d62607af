#pragma once
// Animations: a turntable's poses (the scene's camera turned about an axis through its target,
// frame by frame; every frame is rendered exactly like a still of that pose), and an MP4 writer
// (H.264 through the FFmpeg libraries) for the frames.
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "halo/Image.h"
#include "halo/Scene.h"

namespace halo {

class Volume;

/// A halo setting swept linearly over an animation: `from` at frame 0, `to` at the last frame.
/// Scalars use x; the focus point all three coordinates (world mm).
struct HaloSweep {
    int halo = 0;  ///< index into Scene::halos (files and the command line count from 1)
    /// "opacity" (opacityScale, 0 to 100), "spread" (d, 0 to 1), "focusRadius" (mm, above 0) or
    /// "focusPoint" (world mm; turns the halo's focus region on).
    std::string parameter = "opacity";
    glm::dvec3 from{0}, to{1, 0, 0};
    bool operator==(const HaloSweep&) const = default;
};
/// Whether a sweep may name `parameter` (opacity, spread, focusRadius, focusPoint).
bool isSweepParameter(const std::string& parameter);
/// What to tell a user who named another: "parameter 'x' is not opacity, ...".
std::string unknownSweepParameter(const std::string& parameter);

/// A camera keyframe: at frame `frame` the camera is `camera` (or, with `view` set, the scene's
/// camera moved to that standard view: resolveKeyViews).
struct CameraKey {
    int frame = 0;
    Camera camera;
    std::string view;  ///< "anterior", ... ; empty: `camera` as given
    bool operator==(const CameraKey&) const = default;
};

/// An animation: a turntable (the camera turned about an axis), or with camera keyframes the
/// camera interpolated between them instead; either with halo sweeps.
struct Turntable {
    int frames = 36;
    /// "up" (the camera's up at frame 0) or a patient axis: "S"/"I", "L"/"R", "P"/"A".
    std::string axis = "up";
    double degrees = 360;  ///< the whole turn; frame i is at i * degrees / frames
    int fps = 24;          ///< frames per second of a video
    std::vector<HaloSweep> sweeps;
    /// When not empty the camera follows these (sorted by frame) and does not turn.
    std::vector<CameraKey> keys;
    bool operator==(const Turntable&) const = default;
};

/// Checks a turntable's settings; throws InputError naming the field otherwise.
void validateTurntable(const Turntable& t);
/// Checks the sweeps and keyframes against a scene (the halos exist, values in range, keys in
/// order within the frames, one projection); throws InputError naming the sweep or key.
void validateAnimation(const Turntable& t, const Scene& scene);
/// Replaces each key's `view` by the scene's camera at that standard view of the volume.
void resolveKeyViews(Turntable& t, const Scene& scene, const Volume& volume);
/// The world direction of the turntable's axis for a scene (unit length).
glm::dvec3 turntableAxis(const Turntable& t, const Scene& scene);
/// The camera at (fractional) frame f between the keys: the rotation slerped, the target moved
/// linearly, distance and orthographic height interpolated geometrically (a steady zoom), the
/// field of view linearly; before the first key the first, after the last the last.
Camera keyframeCamera(const std::vector<CameraKey>& keys, double f);
/// The scene of frame i: its camera turned by i * degrees / frames about the axis through the
/// camera's target, or from the keys when there are any; the sweeps applied. Nothing else changes.
Scene turntableFrame(const Scene& scene, const Turntable& t, int i);
/// The animation settings as JSON (stored in the video's metadata beside the scene; the body of
/// an animation file).
std::string turntableJson(const Turntable& t);
/// Reads an animation file's JSON ({"format": "halo-studio-animation", "version": 1, "frames",
/// "fps", "axis", "degrees", "sweeps": [{"halo": 1, "parameter": "opacity", "from": 0, "to": 1}],
/// "keys": [{"frame": 0, "camera": {...as in a scene...}} or {"frame": 0, "view": "left"}]}).
/// Throws InputError naming `origin` and the JSON path.
Turntable animationFromJson(const std::string& text, const std::string& origin);
Turntable readAnimationFile(const std::string& path);
constexpr const char* kAnimationFormat = "halo-studio-animation";
constexpr int kAnimationVersion = 1;

/// Whether `out` names an MP4 video (by its extension, any case).
bool isVideoPath(const std::string& out);
/// Whether `out` names a frame sequence: a file name with one %d or %0Nd (N 1 to 9) and an image
/// extension, e.g. "frames/ct_%04d.png".
bool isFramePattern(const std::string& out);
/// The file of frame i of a pattern ("ct_%04d.png", 7 -> "ct_0007.png"). The pattern is expanded
/// here, never passed to printf.
std::string framePath(const std::string& pattern, int i);

/// Writes frames into an MP4 file (H.264, yuv420p, constant frame rate), atomically: the file
/// appears when finish() succeeds. Images are composited over white where transparent.
class VideoWriter {
public:
    /// Throws InputError for an odd width or height (4:2:0 needs even ones), a missing H.264
    /// encoder, or a file that cannot be written. `comment` goes into the file's metadata.
    VideoWriter(const std::string& path, int width, int height, int fps, const std::string& comment);
    ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;
    void write(const Image& frame);
    void finish();
    int framesWritten() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

/// What an MP4 holds, read back through the FFmpeg libraries (for tests and checks): its frame
/// count, size, codec name, the metadata comment and, when asked, the first frame decoded.
struct VideoInfo {
    int frames = 0, width = 0, height = 0;
    std::string codec, comment;
    Image firstFrame;
};
VideoInfo readVideoInfo(const std::string& path, bool decodeFirstFrame = false);

} // namespace halo
