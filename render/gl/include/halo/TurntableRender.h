#pragma once
// Renders a turntable (Animation.h) with the GL renderer, frame by frame, each frame exactly as
// a still of its pose, into an MP4 or a numbered image sequence.
#include <functional>
#include <string>

#include "halo/Animation.h"
#include "halo/Image.h"

namespace halo {

class Renderer;

struct TurntableOutput {
    /// An .mp4 file, or a frame pattern (isFramePattern: "frames/ct_%04d.png").
    std::string path;
    /// For image frames: bits, alpha. The frame's scene and the animation go into the metadata.
    ImageWriteOptions image;
    /// Called after each frame with (frames done, frames); return false to cancel (Cancelled is
    /// thrown, an unfinished video is removed; frames already written stay).
    std::function<bool(int, int)> progress;
    /// RenderOptions::supersample of every frame (the still's: exportSupersample, Scene.h).
    int supersample = 1;
};

/// Renders every frame of `t` and writes it. Throws InputError for a bad output or a write that
/// fails, RenderError when rendering fails, Cancelled when progress says so.
void renderTurntable(Renderer& r, const Scene& scene, const Turntable& t, const TurntableOutput& out);

} // namespace halo
