#include "halo/TurntableRender.h"

#include "halo/Error.h"
#include "halo/Renderer.h"
#include "halo/SceneIO.h"
#include "halo/Volume.h"

#include <memory>

namespace halo {

void renderTurntable(Renderer& r, const Scene& scene, const Turntable& animation, const TurntableOutput& out) {
    Turntable t = animation;
    if (r.volume()) resolveKeyViews(t, scene, *r.volume());
    validateAnimation(t, scene);
    const bool video = isVideoPath(out.path);
    if (!video && !isFramePattern(out.path))
        throw InputError(out.path + ": a turntable goes to an .mp4 or a frame pattern with %d or %04d and an image "
                                    "extension (e.g. frames/ct_%04d.png)");
    std::unique_ptr<VideoWriter> writer;
    if (video) {
        // The scene (frame 0's pose) and the animation in the video's metadata.
        const std::string comment = "{\"scene\": " + sceneToJson(scene) + ", \"animation\": " + turntableJson(t) + "}";
        writer = std::make_unique<VideoWriter>(out.path, scene.width, scene.height, t.fps, comment);
    }
    RenderOptions ro;
    ro.supersample = out.supersample;
    for (int i = 0; i < t.frames; ++i) {
        const Scene frame = turntableFrame(scene, t, i);
        r.render(frame, frame.width, frame.height, ro);
        const Image img = r.readImage();
        if (writer) {
            writer->write(img);
        } else {
            ImageWriteOptions o = out.image;
            o.sceneJson = sceneToJson(frame);  // each frame reopens as the still of its pose
            writeImage(framePath(out.path, i), img, o);
        }
        if (out.progress && !out.progress(i + 1, t.frames)) throw Cancelled();
    }
    if (writer) writer->finish();
}

} // namespace halo
