#pragma once
// Animations: a turntable's poses (the scene's camera turned about an axis through its target,
// frame by frame; every frame is rendered exactly like a still of that pose), and an MP4 writer
// (H.264 through the FFmpeg libraries) for the frames.
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "halo/Image.h"
#include "halo/Scene.h"

namespace halo {

struct Turntable {
    int frames = 36;
    /// "up" (the camera's up at frame 0) or a patient axis: "S"/"I", "L"/"R", "P"/"A".
    std::string axis = "up";
    double degrees = 360;  ///< the whole turn; frame i is at i * degrees / frames
    int fps = 24;          ///< frames per second of a video
    bool operator==(const Turntable&) const = default;
};

/// Checks a turntable's settings; throws InputError naming the field otherwise.
void validateTurntable(const Turntable& t);
/// The world direction of the turntable's axis for a scene (unit length).
glm::dvec3 turntableAxis(const Turntable& t, const Scene& scene);
/// The scene of frame i: its camera turned by i * degrees / frames about the axis through the
/// camera's target. Nothing else changes.
Scene turntableFrame(const Scene& scene, const Turntable& t, int i);
/// The animation settings as JSON (stored in the video's metadata beside the scene).
std::string turntableJson(const Turntable& t);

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
