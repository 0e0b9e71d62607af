#pragma once
// The GL renderer: view-aligned slices front to back with the volumetric halo pipeline of
// Bruckner & Groeller 2007. Needs a current OpenGL 4.5 core context (any source, see Context.h).
// With no halo active a frame is one pass over all slices: the reference renderer.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "halo/Context.h"
#include "halo/FrameSetup.h"
#include "halo/Image.h"
#include "halo/StageTimes.h"

namespace halo {

class Volume;
class LabelMap;
struct Scene;

struct FrameStats {
    double milliseconds = 0;  ///< wall time of render() including glFinish
    int slices = 0;           ///< K
    int chunks = 0;           ///< slab passes
    /// Slab draws of the seeds-only program (tiles whose pixels are all colour-terminated,
    /// drawn apart on the CPU's tile lists), besides the chunks' own.
    int seedOnlyDraws = 0;
    int generations = 0;      ///< halo generations run
    int skippedGenerations = 0;  ///< generations with nothing to do: the seeds had not changed
    /// Mean fraction of the frame a generation redrew (limited to where the seeds changed).
    double generatedFraction = 0;
    /// Mean fraction of the frame's tiles a slab pass drew (those with samples in its chunk).
    double slabFraction = 0;
    /// Fraction of the tiles with samples that the frame's end found stopped early (opaque, and
    /// their neighbours within the halos' reach too).
    double terminatedFraction = 0;
    /// Slice samples the frame's rays span (the sum of every pixel's slice range), after
    /// empty-space skipping (RenderOptions::brickRanges).
    double raySamples = 0;
    int passes = 0;           ///< draw calls
    /// Times render() made the CPU wait for the GPU (glFinish, read-backs, query results;
    /// gl/Waits.h): with the tile lists on the GPU a few a frame whatever its slice count, on
    /// the CPU two a chunk (docs/halo-pipeline.md, "Tile lists on the GPU").
    int waits = 0;
    bool gpuTileLists = false;  ///< the frame's tile lists were made on the GPU (RenderOptions::tileLists)
    /// RenderOptions::supersample: the frame ran at this many times the size asked on each axis
    /// and was box-downsampled (the other counts are the larger frame's).
    int supersample = 1;
    int programs = 0;         ///< specialised programs compiled so far
    /// The feature defines the slab program was specialised with (what the scene needs).
    std::vector<std::string> features;
    StageTimes stages;        ///< with RenderOptions::timeStages
};

/// Where a frame with halos makes its tile lists (RenderOptions::tileLists).
enum class TileLists {
    /// On the GPU where it can (GpuTileLists::supported), except on a software rasteriser
    /// (llvmpipe), where the compute passes cost more than the waits they save.
    Automatic,
    Cpu,        ///< read back after every chunk and made on the CPU (the path before; for tests)
    Gpu,        ///< on the GPU; the CPU where it cannot
};

struct RenderOptions {
    /// Called between chunks with the fraction done; return false to cancel (throws Cancelled).
    std::function<bool(double)> progress;
    /// Generate the whole halo field every time instead of only where the seeds changed (the
    /// same image, slower; for tests and benchmarks that compare the two).
    bool fullGeneration = false;
    /// Stop tiles early once they and their neighbours within the halos' reach are opaque
    /// (FramePlan::tileTermination; the image changes by less than 1 - that opacity). Off for
    /// tests that compare the halo buffers, which it changes behind opaque pixels.
    bool tileTermination = true;
    /// Stop shading and compositing a ray's samples once its pixel is
    /// FramePlan::colorTermination opaque; with halos they still seed (the image changes by at
    /// most 1 - that opacity). Off for the test of that bound.
    bool colorTermination = true;
    /// Empty-space skipping per ray: each ray starts at the first brick it meets whose values can
    /// show or seed and ends after the last (VolumeTextures::occupancy); off, every ray spans the
    /// box of all such bricks. The same image (tests compare the two).
    bool brickRanges = true;
    /// Where the tile lists of the slab passes, the generations and tile termination are made
    /// (the same tiles and image either way).
    TileLists tileLists = TileLists::Automatic;
    /// Render one tile of a larger image (FrameSetup.h; TiledRender.h puts tiles together).
    FrameWindow window;
    /// Measure FrameStats::stages (waits for the GPU after every stage; for benchmarks).
    bool timeStages = false;
    /// Box-filter the profiles whenever the scene asks, also where every profile is one linear
    /// piece (FramePlan::profileFilter leaves the filter out there: the image within 6/255; for
    /// the test that shows it).
    bool profileFilterEverywhere = false;
    /// Render at supersample x the size on each axis and box-downsample into the width x height
    /// image that readImage and drawTo give (exportSupersample in Scene.h says when an export
    /// does). 1 to 4, not with a window; the larger frame must fit GL_MAX_VIEWPORT_DIMS. The
    /// halo buffers (readHaloBuffers) stay at the larger size.
    int supersample = 1;
};

/// Halo buffers read back after a frame: group by group (FramePlan::groups), 4 floats a pixel,
/// bottom-up.
struct HaloBuffers {
    std::vector<float> seed, field, accumulated;
    int fieldWidth = 0, fieldHeight = 0;  ///< the field's size (half the frame's at half resolution)
    int groups = 1;                       ///< groups of four channels
};

class Renderer {
public:
    /// Loads GL entry points through `loader` for the current context. Throws ContextError when
    /// the context is not OpenGL 4.5 core or lacks a needed feature.
    explicit Renderer(const ProcLoader& loader);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Uploads the volume as 3D textures: one of each kind, or, past the limits of one texture
    /// (setTextureLimits), several bricks along one axis that every pass reads across without a
    /// seam. Throws RenderError when no such split fits or GPU memory runs out (the message says
    /// which); the previous volume stays in place then.
    void setVolume(std::shared_ptr<const Volume> volume);
    const Volume* volume() const;
    /// The limits of one volume texture for the next setVolume: at most `maxSize` texels per
    /// axis (0 or more than GL_MAX_3D_TEXTURE_SIZE: the GL's) and `budgetMiB` MiB (0: 1024), the
    /// gradients' texture counting (8 bytes a voxel). For tests and GPUs with little memory; the
    /// environment's HALO_MAX_TEXTURE_SIZE and HALO_TEXTURE_BUDGET_MB set them when the renderer
    /// is made (a value that is not a positive whole number is refused, naming the variable).
    void setTextureLimits(int maxSize, int budgetMiB);
    /// Called while the volume's textures are made (setVolume; the gradients on the first frame
    /// that needs them) with what is made ("uploading", "gradients") and the fraction done.
    void setUploadProgress(std::function<void(const char* what, double fraction)> progress);
    /// How many textures of each kind the volume is held in (1 when it fits one).
    int volumeBricks() const;
    /// Bytes of volume textures held now (values, gradients, colours, labels).
    std::size_t textureBytes() const;
    /// Uploads a label map on the volume's grid (LabelMap.h); frames then apply the scene's label
    /// styles and label influences. Null removes it; a new volume of another grid drops it.
    /// Throws RenderError when the grid differs or the GPU lacks memory or texture units.
    void setLabels(std::shared_ptr<const LabelMap> labels);
    const LabelMap* labels() const;

    /// Renders a frame into the renderer's own target. Throws RenderError, Cancelled.
    FrameStats render(const Scene& scene, int width, int height, const RenderOptions& options = {});
    /// The last frame, premultiplied RGBA float, bottom-up, at the size asked (downsampled when
    /// supersampled).
    Image readImage() const;
    /// The last frame's halo buffers (for tests that check every buffer), at the size the frame
    /// ran at: a supersampled frame's are RenderOptions::supersample times larger on each axis.
    HaloBuffers readHaloBuffers() const;
    /// Draws the last frame into framebuffer `fbo` at (x, y) (for the Qt view).
    void drawTo(unsigned fbo, int x, int y, int width, int height) const;

    /// Runs the GL halo generation (gradient + N spreading passes) on a seed image of w x h RGBA
    /// floats, with per-channel spreading d; returns H. Shares the passes of render().
    std::vector<float> generateHaloField(const std::vector<float>& seedRGBA, int w, int h,
                                         int passes, glm::vec4 spread);

    /// GL_RENDERER and GL_VERSION of the context.
    std::string glInfo() const;
    /// GL_MAX_3D_TEXTURE_SIZE.
    int max3DTextureSize() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

} // namespace halo
