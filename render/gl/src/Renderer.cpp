// The GL renderer: the frame loop of Section 4 of the paper over the stages in
// render/gl/src/pipeline/ (docs/halo-pipeline.md draws them and says what each reads and writes):
//   plan -> lookup tables -> empty-space box and screen rectangle -> targets ->
//   for each chunk of M slices: [generation -> update] -> slab pass -> merge
//   -> last generation (emissive) -> final pass over the background.
// With no active halo there is one chunk (all slices) and no halo work: the reference renderer.
// The CPU reference (CpuReference.cpp) runs the same stages in double precision.
#include "halo/Renderer.h"

#include "halo/Error.h"
#include "halo/FramePlan.h"
#include "halo/GlBindings.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

#include "gl/GLObjects.h"
#include "pipeline/FrameTargets.h"
#include "pipeline/GpuTileLists.h"
#include "pipeline/HaloPasses.h"
#include "pipeline/LookupTables.h"
#include "pipeline/PassContext.h"
#include "pipeline/SlabPass.h"
#include "pipeline/Uniforms.h"
#include "pipeline/VolumeTextures.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

namespace halo {

using pipeline::ScreenRect;
using pipeline::Uniforms;

namespace {

// The pixel rectangle the box [clipLo, clipHi] of `fs` covers, grown by `grow` pixels (the halo
// reach); the whole frame when a corner lies behind a perspective eye.
ScreenRect coveredRect(const FrameSetup& fs, double grow) {
    const int width = fs.width, height = fs.height, fullW = fs.fullWidth, fullH = fs.fullHeight;
    const glm::dmat4 proj = fs.perspective
                                ? glm::dmat4(glm::perspective(2.0 * std::atan(fs.tanHalfFovY), fs.aspect, 1e-3, 1e9))
                                : glm::dmat4(glm::ortho(-fs.orthoHalfHeight * fs.aspect, fs.orthoHalfHeight * fs.aspect,
                                                        -fs.orthoHalfHeight, fs.orthoHalfHeight, -1e9, 1e9));
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 t((c & 1 ? fs.clipHi.x : fs.clipLo.x), (c & 2 ? fs.clipHi.y : fs.clipLo.y),
                           (c & 4 ? fs.clipHi.z : fs.clipLo.z));
        const glm::dvec3 p = (t - 0.5) * fs.extent;
        const glm::dvec4 e = fs.view * glm::dvec4(fs.axes * p, 1.0);
        if (fs.perspective && -e.z < 1e-3) return {0, 0, width, height};
        const glm::dvec4 q = proj * e;
        const double sx = (q.x / q.w * 0.5 + 0.5) * fullW - fs.offsetX, sy = (q.y / q.w * 0.5 + 0.5) * fullH - fs.offsetY;
        x0 = std::min(x0, sx); x1 = std::max(x1, sx); y0 = std::min(y0, sy); y1 = std::max(y1, sy);
    }
    return {std::clamp(int(std::floor(x0 - grow)), 0, width), std::clamp(int(std::floor(y0 - grow)), 0, height),
            std::clamp(int(std::ceil(x1 + grow)), 0, width), std::clamp(int(std::ceil(y1 + grow)), 0, height)};
}

} // namespace

struct Renderer::Impl {
    ProcLoader loader;
    pipeline::PassContext ctx;
    pipeline::VolumeTextures volume;
    int maxTextureSize = 0, textureBudgetMiB = 0;  // setTextureLimits
    std::optional<pipeline::LookupTables> luts;  // made once the GL functions are loaded
    pipeline::FrameTargets targets;
    pipeline::SlabPass slab;
    pipeline::HaloPasses halos;
    pipeline::GpuTileLists tileLists;
    // llvmpipe (or another software rasteriser): a wait costs nothing there, and the compute
    // passes that make the tile lists on the GPU cost 8-14 ms a chunk, a halo frame 21-95% more
    // (docs/halo-pipeline.md, "Tile lists on the GPU"): TileLists::Automatic keeps the CPU's.
    bool softwareGl = false;

    // The final pass: the colour `tex` over `background` into the bound framebuffer, offset.
    void finalPass(GLuint tex, glm::dvec4 background, glm::ivec2 offset) {
        const GLuint fin = ctx.shaders.program("fullscreen.vert", "final.frag");
        const Uniforms uf{fin};
        uf.v4("uBackground", background);
        uf.i2("uOffset", offset);
        glBindTextureUnit(kUnitColor, tex);
        ctx.draw(fin);
    }
    // Supersampled frames (RenderOptions::supersample): the frame's `out` box-averaged into
    // `down`, which readImage and drawTo then give.
    int supersample = 1;
    gl::Texture down;
    gl::Framebuffer downFbo;
    int downW = 0, downH = 0;
    GLuint shownTexture() const { return supersample > 1 ? down.id() : targets.out.id(); }
    void downsample(int width, int height, int factor);
    // One frame at width x height (render() asks for the supersampled size).
    FrameStats frame(const Scene& scene, int width, int height, const RenderOptions& options);
    // The state every slab pass relies on: set at the start and again after each progress
    // callback, since a caller that processes events there (or shares the context) may have
    // changed the viewport, the scissor or the bindings.
    void frameState(const FramePlan& plan) {
        ctx.frameState();
        glBindTextureUnit(kUnitSliceRange, targets.sliceRange.id());
        volume.bind(plan);
        volume.bindSolidField(plan);
        luts->bind(plan);
    }
};

Renderer::Renderer(const ProcLoader& loader) : d_(std::make_unique<Impl>()) {
    d_->loader = loader;
    auto trampoline = [](void* user, const char* name) -> GLADapiproc {
        return reinterpret_cast<GLADapiproc>((*static_cast<ProcLoader*>(user))(name));
    };
    const int version = gladLoadGLUserPtr(trampoline, &d_->loader);
    if (!version) throw ContextError("cannot load OpenGL entry points (no current context?)");
    const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major < 4 || (major == 4 && minor < 5))
        throw ContextError("OpenGL 4.5 is required; the context offers " + std::to_string(major) +
                           "." + std::to_string(minor) + " (" + glInfo() + ")");
    d_->ctx.vao = gl::createVertexArray();
    const std::string info = glInfo();
    d_->softwareGl = info.find("llvmpipe") != std::string::npos || info.find("softpipe") != std::string::npos;
    // HALO_TILE_LISTS=cpu or gpu: what TileLists::Automatic means (to time both with one binary).
    if (const char* v = std::getenv("HALO_TILE_LISTS"); v && *v) {
        const std::string w = v;
        if (w != "cpu" && w != "gpu") throw RenderError("HALO_TILE_LISTS=" + w + " is neither cpu nor gpu");
        d_->softwareGl = w == "cpu";
    }
    d_->luts.emplace();
    gl::checkError("creating the renderer");
    auto env = [](const char* name) {
        const char* v = std::getenv(name);
        if (!v || !*v) return 0;
        char* end = nullptr;
        const long n = std::strtol(v, &end, 10);
        if (*end || n < 1 || n > (1L << 30))
            throw RenderError(std::string(name) + "=" + v + " is not a positive whole number");
        return int(n);
    };
    setTextureLimits(env("HALO_MAX_TEXTURE_SIZE"), env("HALO_TEXTURE_BUDGET_MB"));
}

void Renderer::setTextureLimits(int maxSize, int budgetMiB) {
    d_->maxTextureSize = std::max(0, maxSize);
    d_->textureBudgetMiB = std::max(0, budgetMiB);
}

void Renderer::setUploadProgress(std::function<void(const char*, double)> progress) {
    d_->volume.progress = std::move(progress);
}

int Renderer::volumeBricks() const { return d_->volume.volume() ? d_->volume.partition().count : 0; }

std::size_t Renderer::textureBytes() const { return d_->volume.textureBytes(); }

Renderer::~Renderer() = default;

std::string Renderer::glInfo() const {
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(r ? r : "?") + ", OpenGL " + (v ? v : "?");
}

int Renderer::max3DTextureSize() const {
    GLint n = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &n);
    return n;
}

const Volume* Renderer::volume() const { return d_->volume.volume(); }

namespace {
// Fails unless the GPU offers texture unit `unit` (what needs it names the error).
void requireTextureUnit(int unit, const char* what) {
    GLint units = 0;
    glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
    if (units <= unit)
        throw RenderError(std::string(what) + " need " + std::to_string(unit + 1) + " texture units; this GPU offers " +
                          std::to_string(units));
}
} // namespace

void Renderer::setVolume(std::shared_ptr<const Volume> vol) {
    if (vol && vol->hasColor()) requireTextureUnit(kUnitColorVolume, "colour volumes");
    pipeline::TextureLimits limits;
    limits.maxSize = max3DTextureSize();
    if (d_->maxTextureSize > 0) limits.maxSize = std::min(limits.maxSize, d_->maxTextureSize);
    if (d_->textureBudgetMiB > 0) limits.budgetBytes = std::size_t(d_->textureBudgetMiB) << 20;
    d_->volume.upload(std::move(vol), limits);
}

const LabelMap* Renderer::labels() const { return d_->volume.labels(); }

void Renderer::setLabels(std::shared_ptr<const LabelMap> labels) {
    if (labels) requireTextureUnit(kUnitSolidField, "label maps");
    d_->volume.uploadLabels(std::move(labels));
}

FrameStats Renderer::render(const Scene& scene, int width, int height, const RenderOptions& options) {
    Impl& d = *d_;
    if (!d.volume.volume()) throw RenderError("no volume loaded");
    const int k = options.supersample;
    if (k < 1 || k > 4) throw RenderError("supersample " + std::to_string(k) + " is not 1 to 4");
    if (k > 1 && !options.window.whole()) throw RenderError("a window of a larger image cannot be supersampled");
    const auto t0 = std::chrono::steady_clock::now();
    while (glGetError() != GL_NO_ERROR) {}  // errors left by the caller's own GL work are not this frame's
    GLint maxView[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxView);
    if (width * k > maxView[0] || height * k > maxView[1])
        throw RenderError("viewport " + std::to_string(width * k) + "x" + std::to_string(height * k) +
                          (k > 1 ? " (" + std::to_string(width) + "x" + std::to_string(height) + " supersampled " +
                                       std::to_string(k) + "x)"
                                 : std::string()) +
                          " exceeds the GL limit " + std::to_string(maxView[0]) + "x" + std::to_string(maxView[1]));
    d.supersample = 1;  // until the frame is done: a failed frame shows nothing stale
    FrameStats stats = d.frame(scene, width * k, height * k, options);
    if (k > 1) {
        d.downsample(width, height, k);
        gl::checkError("downsampling a supersampled frame");
    }
    d.supersample = k;
    stats.supersample = k;
    stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return stats;
}

void Renderer::Impl::downsample(int width, int height, int factor) {
    gl::FramebufferGuard guard;
    if (width != downW || height != downH || !down) {
        down = gl::createTexture2D(width, height);
        downFbo = gl::createFramebuffer({down.id()});
        downW = width;
        downH = height;
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, downFbo.id());
    glBindVertexArray(ctx.vao.id());
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    const GLuint prog = ctx.shaders.program("fullscreen.vert", "downsample.frag");
    Uniforms{prog}.i("uFactor", factor);
    glBindTextureUnit(kUnitColor, targets.out.id());
    ctx.draw(prog);
}

FrameStats Renderer::Impl::frame(const Scene& scene, int width, int height, const RenderOptions& options) {
    Impl& d = *this;
    const auto t0 = std::chrono::steady_clock::now();
    gl::FramebufferGuard guard;
    FrameStats stats;
    const long long waits0 = d.ctx.waits.count();
    d.ctx.startTiming(options.timeStages ? &stats.stages : nullptr);

    // 1. The plan and the scene's functions as tables.
    const Volume& vol = *d.volume.volume();
    FramePlan plan = makeFramePlan(scene, vol, width, height, d.volume.autoGradientScale(), options.window,
                                   d.volume.labels());
    if (options.profileFilterEverywhere && scene.render.profileFilter) plan.filterMask = plan.occlusiveMask | plan.emissiveMask;
    d.luts->bake(scene, plan);
    // 2. Rays clipped to the occupied bricks (and the crop box); passes scissored to the
    //    rectangle they and the halos' reach cover.
    FrameSetup clipped = plan.setup;
    glm::dvec3 lo, hi;
    const pipeline::BrickOccupancy occupancy = d.volume.occupancy(*d.luts, plan);
    if (d.volume.occupiedBox(occupancy, lo, hi)) {
        clipped.clipLo = glm::max(plan.setup.clipLo, lo);
        clipped.clipHi = glm::min(plan.setup.clipHi, hi);
    } else {
        clipped.clipLo = glm::dvec3(0.5);  // nothing to see: an empty range
        clipped.clipHi = glm::dvec3(-0.5);
    }
    const double reach = plan.anyHalo() ? double(1 << plan.field.passes) * plan.field.scale() + plan.field.scale() : 0.0;
    d.ctx.width = width;
    d.ctx.height = height;
    d.ctx.rect = coveredRect(clipped, 2.0 + reach);
    d.ctx.passes = 0;
    // 3. Targets, slice ranges and programs.
    d.targets.ensure(width, height, plan.groups, plan.components);
    if (plan.anyHalo()) {
        d.targets.ensureField(plan.field);
        d.targets.ensureDepthWindow(plan.lag);
    }
    d.targets.clearForFrame(plan.anyHalo());
    d.targets.updateSliceRanges(clipped, options.brickRanges ? &occupancy : nullptr);
    pipeline::GpuTileLists* lists = nullptr;
    const bool gpuLists = options.tileLists == TileLists::Gpu || (options.tileLists == TileLists::Automatic && !d.softwareGl);
    if (plan.anyHalo() && gpuLists &&
        pipeline::GpuTileLists::supported(width, height, plan.field.passes, plan.lag)) {
        lists = &d.tileLists;
        lists->begin(d.ctx, d.targets, plan.chunks, plan.lag);
    }
    d.slab.begin(d.ctx, scene, plan, d.volume,
                 pipeline::HaloPasses::limitedGeneration(plan, options.fullGeneration, lists != nullptr),
                 options.tileTermination, lists, options.colorTermination);
    if (plan.anyHalo()) d.halos.begin(d.ctx, d.targets, plan, options.fullGeneration, lists);
    d.frameState(plan);
    d.ctx.mark(&StageTimes::setup);

    // 4. The chunks of M slices, front to back, a generation before each but the first.
    for (int g = 0; g < plan.chunks; ++g) {
        if (options.progress) {
            if (!options.progress(double(g) / plan.chunks)) {
                glDisable(GL_SCISSOR_TEST);
                throw Cancelled();
            }
            d.frameState(plan);
        }
        if (g > 0 && plan.anyHalo()) d.halos.generation();
        d.slab.draw(g, d.targets);
        d.ctx.mark(&StageTimes::slab);
        if (plan.anyHalo()) {
            d.halos.merge(g, d.slab.lastTiles());
            d.ctx.mark(&StageTimes::merge);
        }
    }
    if (plan.anyHalo()) d.halos.finish();

    // 5. Over the background, whole viewport.
    glDisable(GL_SCISSOR_TEST);
    const glm::dvec4 bg = scene.render.background;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.targets.outFbo.id());
    d.finalPass(d.targets.color[d.targets.ci].id(),
                scene.render.transparentBackground ? glm::dvec4(0) : glm::dvec4(glm::dvec3(bg) * bg.a, bg.a), {0, 0});
    d.ctx.waits.finish();
    d.ctx.mark(&StageTimes::final);
    d.ctx.timing = nullptr;
    gl::checkError("rendering a frame");

    if (lists) {  // the statistics the GPU counted, one read
        lists->readStats(d.ctx.waits);
        d.slab.finishFrame(plan.chunks, d.targets);
        d.halos.finishFrame();
    }
    stats.gpuTileLists = lists != nullptr;
    stats.slices = plan.setup.sliceCount;
    stats.chunks = plan.chunks;
    stats.features = d.slab.features();
    stats.slabFraction = d.slab.drawnFraction();
    stats.raySamples = d.targets.raySamples();
    stats.terminatedFraction = d.slab.terminatedFraction();
    stats.seedOnlyDraws = d.slab.seedOnlyDraws();
    if (plan.anyHalo()) {
        stats.generations = d.halos.generations();
        stats.skippedGenerations = d.halos.skippedGenerations();
        stats.generatedFraction = d.halos.generatedFraction();
    }
    stats.passes = d.ctx.passes;
    stats.waits = int(d.ctx.waits.count() - waits0);
    stats.programs = d.ctx.shaders.compiledPrograms();  // the cache holds at most its bound
    stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return stats;
}

Image Renderer::readImage() const {
    const pipeline::FrameTargets& t = d_->targets;
    const bool down = d_->supersample > 1;
    Image img(down ? d_->downW : t.width(), down ? d_->downH : t.height());
    if (img.width > 0)
        d_->ctx.waits.readTexture(d_->shownTexture(), GL_RGBA, GL_FLOAT, GLsizei(img.pixels.size() * sizeof(float)),
                                  img.pixels.data());
    return img;
}

HaloBuffers Renderer::readHaloBuffers() const {
    const pipeline::FrameTargets& t = d_->targets;
    HaloBuffers b;
    b.groups = t.groups();
    const std::size_t n = std::size_t(t.width()) * t.height() * 4 * std::size_t(b.groups);
    auto read = [&](GLuint t, std::vector<float>& v) {
        v.resize(n);
        if (n) d_->ctx.waits.readTexture(t, GL_RGBA, GL_FLOAT, GLsizei(n * sizeof(float)), v.data());
    };
    read(t.seed.id(), b.seed);
    b.fieldWidth = t.fieldLayout().width;
    b.fieldHeight = t.fieldLayout().height;
    b.field.resize(std::size_t(b.fieldWidth) * b.fieldHeight * 4 * std::size_t(b.groups));
    if (!b.field.empty() && t.lastField)
        d_->ctx.waits.readTexture(t.lastField, GL_RGBA, GL_FLOAT, GLsizei(b.field.size() * sizeof(float)), b.field.data());
    read(t.acc[t.ai].id(), b.accumulated);
    // Channels the images do not hold (FramePlan::components) read as 0 (GL returns 1 for alpha).
    const std::size_t c = std::size_t(t.components());
    for (std::vector<float>* v : {&b.seed, &b.field, &b.accumulated})
        for (std::size_t i = 0; i < v->size() && c < 4; ++i)
            if (i % 4 >= c) (*v)[i] = 0.0f;
    return b;
}

void Renderer::drawTo(unsigned fbo, int x, int y, int width, int height) const {
    Impl& d = *d_;
    if (d.targets.width() == 0) return;
    gl::FramebufferGuard guard;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glViewport(x, y, width, height);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glBindVertexArray(d.ctx.vao.id());
    d.finalPass(d.shownTexture(), glm::dvec4(0), {x, y});
}

std::vector<float> Renderer::generateHaloField(const std::vector<float>& seedRGBA, int w, int h,
                                               int passes, glm::vec4 spread) {
    Impl& d = *d_;
    if (seedRGBA.size() != std::size_t(w) * h * 4) throw RenderError("seed image size mismatch");
    gl::FramebufferGuard guard;
    d.supersample = 1;  // the targets now hold this, not a supersampled frame
    d.targets.ensure(w, h, 1);
    HaloFieldLayout layout = haloFieldLayout(HaloSharedSettings{}, w, h);
    layout.passes = std::clamp(passes, 0, 16);
    layout.stepScale = 1.0;  // the passes asked for, whole steps 2^(N-i) (generateHaloFieldCpu's default)
    d.targets.ensureField(layout);
    glTextureSubImage2D(d.targets.seed.id(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, seedRGBA.data());  // one group: 2D
    glBindVertexArray(d.ctx.vao.id());
    glViewport(0, 0, w, h);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    const GLuint field = pipeline::HaloPasses::generate(d.ctx, d.targets, d.targets.seed.id(), layout.passes,
                                                        {spread});
    std::vector<float> out(seedRGBA.size());
    d.ctx.waits.readTexture(field, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(float)), out.data());
    gl::checkError("generating a halo field");
    return out;
}

} // namespace halo
