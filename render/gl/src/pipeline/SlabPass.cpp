#include "pipeline/SlabPass.h"

#include "halo/GlBindings.h"
#include "halo/Scene.h"
#include "pipeline/SlabVariant.h"
#include "pipeline/Uniforms.h"
#include "pipeline/VolumeTextures.h"

#include "halo/Volume.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace halo::pipeline {

void SlabPass::begin(PassContext& ctx, const Scene& scene, const FramePlan& plan, const VolumeTextures& volume,
                     bool mergeSeeds, bool tileTermination, GpuTileLists* gpuLists, bool colorTermination) {
    ctx_ = &ctx;
    colorTermination_ = colorTermination;
    plan_ = &plan;
    mergeSeeds_ = plan.anyHalo() && mergeSeeds;
    tiled_ = plan.anyHalo();
    gpu_ = tiled_ ? gpuLists : nullptr;
    termination_ = tiled_ && tileTermination && plan.tileTermination <= 1.0;
    // A seed changed at a pixel changes the field within 2^N pixels, and what reads A (the
    // update, the occlusive tint) reads it one pixel further (HaloPasses::buildTiles). A reduced
    // field: the field pixel holding it, 2^N + 1 field pixels around (the bilinear reads), and
    // the pixel the profile filter reads beyond.
    const HaloFieldLayout& fl = plan.field;
    const int reach = !fl.scaled() ? (1 << fl.passes) + 1
                                        : int(std::ceil(((1 << fl.passes) + 3) * fl.scale())) + 1;
    terminationReach_ = (reach + kGenerationTile - 1) / kGenerationTile;
    lastMask_.clear();
    opaque_.clear();
    stopped_.clear();
    terminatedFraction_ = 0;
    // The seed crossings' previous point from the last chunk's sample, kept in an image, instead
    // of sampled again (where the GL offers the unit).
    GLint units = 0;
    glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
    SlabVariant v = slabVariant(scene, plan, mergeSeeds_, termination_, units > kUnitPrevPoint);
    v.bricks = volume.brickDefines(plan);
    prevPoint_ = v.halos && v.seedCrossings && v.prevPoint;
    features_ = v.defines();
    program_ = ctx.shaders.program(v.vertexShader(), "slab.frag", features_);
    drawnSum_ = 0;
    draws_ = 0;
    scene_ = &scene;
    volume_ = &volume;
    setUniforms(program_);
    // Opaque tiles apart only where the colour stops no later than the tiles count as opaque.
    splitOpaque_ = termination_ && mergeSeeds_ && !gpu_ && colorTermination && plan.colorTermination <= plan.tileTermination;
    seedProgram_ = 0;
    seedOnlyDraws_ = 0;
    if (splitOpaque_) {
        v.seedsOnly = true;
        seedFeatures_ = v.defines();
    }
}

void SlabPass::setUniforms(GLuint prog) const {
    const FramePlan& plan = *plan_;
    const Scene& scene = *scene_;
    const VolumeTextures& volume = *volume_;
    const glm::dvec3 spacing = volume.volume()->spacing();
    const FrameSetup& fs = plan.setup;
    const Uniforms u{prog};
    volume.setBrickUniforms(prog);
    u.m4("uEyeToTex", fs.eyeToTex);
    u.m4("uEyeToWorld", glm::inverse(fs.view));
    u.m3("uWorldToEye", glm::dmat3(fs.view));
    u.m3("uAxes", fs.axes);
    u.v2("uViewport", {fs.fullWidth, fs.fullHeight});
    u.v2("uWindowOffset", {fs.offsetX, fs.offsetY});
    u.f("uTanHalfFov", fs.tanHalfFovY);
    u.f("uAspect", fs.aspect);
    u.f("uOrthoHalfHeight", fs.orthoHalfHeight);
    u.f("uDmin", fs.dmin);
    u.f("uStep", fs.step);
    u.f("uUnit", fs.unitLength);
    u.v3("uTexStep", 1.0 / glm::dvec3(fs.dims));
    u.v3("uVolumeDims", glm::dvec3(fs.dims));
    u.v3("uGradAxis", fs.unitLength / (2.0 * spacing));
    const Lighting& L = scene.render.lighting;
    u.v4("uLight", {L.ambient, L.diffuse, L.specular, L.shininess});
    u.f("uTermination", plan.termination);
    // The colour stops no later than the ray (without halos they are the same opacity).
    u.f("uColorTermination", std::min(plan.termination, colorTermination_ ? plan.colorTermination : 2.0));
    u.f("uTileTermination", plan.tileTermination);
    u.f("uTfMaxAlphaInv", plan.tfMaxAlpha > 0 ? 1.0 / plan.tfMaxAlpha : 0.0);
    HaloValues alpha{}, beta{}, gscale{}, linScale{}, hdMean{}, opacity{}, focusT{};
    hdMean.fill(1.0);
    glm::vec4 focus[kMaxHalos] = {};
    for (int j = 0; j < kMaxHalos; ++j) {
        const HaloChannel& c = plan.halos[j];
        if (!c.active) continue;
        alpha[j] = c.alpha;
        beta[j] = c.beta;
        gscale[j] = std::log2(std::max(c.gradientScale, kPowMinBase));
        linScale[j] = c.gradientScale;
        hdMean[j] = c.hdMean;
        opacity[j] = c.opacityScale;
        if (c.params.focus.enabled) {
            focus[j] = glm::vec4(glm::vec3(c.params.focus.point), float(c.params.focus.radius));
            focusT[j] = c.params.focus.transition;
        }
    }
    const int G = plan.groups;
    u.v4s("uHaloAlpha", perGroup(alpha, G));
    u.v4s("uHaloBeta", perGroup(beta, G));
    u.v4s("uLogGradScale", perGroup(gscale, G));
    u.v4s("uGradScale", perGroup(linScale, G));
    u.v4s("uHdMean", perGroup(hdMean, G));
    std::vector<glm::ivec4> whole(std::size_t(G), glm::ivec4(0));
    for (int j = 0; j < 4 * G; ++j) whole[std::size_t(j / 4)][j % 4] = wholeBeta(plan.halos[std::size_t(j)]);
    u.iv4s("uWholeBeta", whole);
    u.v4s("uOpacityScale", perGroup(opacity, kMaxHaloGroups));
    glProgramUniform4fv(prog, u.loc("uFocus"), kMaxHalos, &focus[0][0]);
    u.v4s("uFocusTransition", perGroup(focusT, G));
    // The cut surfaces seeds fade towards (the scene's crop box, not the occupied one).
    u.v3("uCutLo", fs.clipLo);
    u.v3("uCutHi", fs.clipHi);
    u.v3("uExtent", fs.extent);
    glm::vec4 planes[kMaxClipPlanes] = {};
    const int np = std::min(kMaxClipPlanes, int(fs.planesEye.size()));
    for (int i = 0; i < np; ++i) planes[i] = glm::vec4(fs.planesEye[std::size_t(i)]);
    glProgramUniform4fv(prog, u.loc("uPlanes"), kMaxClipPlanes, &planes[0][0]);
    u.f("uCutFadeInv", plan.cutFade > 0 ? 1.0 / plan.cutFade : 0.0);
}

void SlabPass::draw(int g, FrameTargets& t) {
    const int first = plan_->chunkFirst(g), last = plan_->chunkLast(g);
    ++draws_;
    drewTiles_ = false;
    if (!tiled_) {  // the reference renderer: one pass over every slice
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.slabFbo[1 - t.ci].id());
        glBindTextureUnit(kUnitColor, t.color[t.ci].id());
        glBindTextureUnit(kUnitAccumulated, t.acc[t.ai].id());
        const Uniforms u{program_};
        u.i("uKBegin", first);
        u.i("uKEnd", last);
        ctx_->draw(program_);
        t.ci = 1 - t.ci;
        drawnSum_ += 1.0;
        return;
    }
    // In place: colour (and S) are read and written at the same texel by the same invocation,
    // allowed after a barrier; only the tiles some ray of which has samples in [first, last].
    // Without the merge the chunk's seeds outside them stay those of an earlier chunk, which S
    // already holds: the merge leaves S as it is there.
    if (gpu_) {
        // The same tiles, listed on the GPU: the last chunk's open marks were made visible by
        // the barrier the generation between the two chunks issued (HaloPasses::generation).
        if (termination_ && g > 0) gpu_->updateOpaque(terminationReach_);
        gpu_->slabList(first, last, termination_ ? terminationReach_ : -1, g);
        tiles_.useList(*gpu_, GpuTileLists::kSlab);
        drawMain_ = true;
        drawSeeds_ = false;
    } else if (!cpuTiles(g, first, last, t)) {
        return;
    }
    if (termination_) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBufferOpenTiles, t.openTiles.id());
    if (prevPoint_) {
        t.ensurePrevPoint();
        glBindTextureUnit(kUnitPrevPoint, t.prevPoint.id());
    }
    if (mergeSeeds_) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, (prevPoint_ ? t.slabMergePrevFbo : t.slabMergeFbo)[t.ci].id());
        glBindTextureUnit(kUnitSeed, t.seed.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBufferDirtyTiles, t.dirtyTiles.id());
    } else {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, (prevPoint_ ? t.slabPrevFbo : t.slabFbo)[t.ci].id());
    }
    glBindTextureUnit(kUnitColor, t.color[t.ci].id());
    glBindTextureUnit(kUnitAccumulated, t.acc[t.ai].id());
    if (drawSeeds_ && !seedProgram_) {  // the frame's first opaque tile
        seedProgram_ = ctx_->shaders.program("tiles.vert", "slab.frag", seedFeatures_);
        setUniforms(seedProgram_);
    }
    glTextureBarrier();
    // The two lists hold other tiles, and a pixel reads and writes only its own texels: no
    // barrier between them.
    for (const auto& [on, prog, list] : {std::tuple{drawMain_, program_, &tiles_}, std::tuple{drawSeeds_, seedProgram_, &seedTiles_}}) {
        if (!on) continue;
        const Uniforms u{prog};
        u.i("uTilesX", t.tilesX);
        u.i("uKBegin", first);
        u.i("uKEnd", last);
        list->draw(prog, ctx_->vao.id());
        ++ctx_->passes;
    }
    seedOnlyDraws_ += drawSeeds_;
    drewTiles_ = true;
}

bool SlabPass::cpuTiles(int g, int first, int last, FrameTargets& t) {
    if (termination_ && g > 0 && !lastMask_.empty()) updateTermination(t);
    mask_.assign(t.tileFirst.size(), 0);
    for (std::size_t i = 0; i < mask_.size(); ++i)
        mask_[i] = t.tileFirst[i] <= last && t.tileLast[i] >= first && (stopped_.empty() || !stopped_[i]);
    if (termination_) lastMask_ = mask_;
    drawSeeds_ = false;
    int seedTiles = 0;
    if (splitOpaque_ && !opaque_.empty()) {
        seedMask_.assign(mask_.size(), 0);
        for (std::size_t i = 0; i < mask_.size(); ++i) {
            seedMask_[i] = mask_[i] && opaque_[i];
            mask_[i] = mask_[i] && !opaque_[i];
        }
        const TileSet seeds = tileRuns(seedMask_, t.tilesX, t.tilesY, t.width(), t.height());
        seedTiles = seeds.tiles;
        drawSeeds_ = !seeds.empty();
        if (drawSeeds_) seedTiles_.upload(seeds);
    }
    const TileSet set = tileRuns(mask_, t.tilesX, t.tilesY, t.width(), t.height());
    // Both lists as one fraction, summed as the GPU's lists are (TileLists compares the two exactly).
    drawnSum_ += mask_.empty() ? 0.0 : double(set.tiles + seedTiles) / double(mask_.size());
    drawMain_ = !set.empty();
    if (drawMain_) tiles_.upload(set);
    return drawMain_ || drawSeeds_;
}

void SlabPass::finishFrame(int chunks, const FrameTargets& t) {
    if (!gpu_) return;
    const int n = gpu_->tiles();
    drawnSum_ = 0;
    for (int g = 0; g < chunks && n > 0; ++g) drawnSum_ += double(gpu_->chunkTiles(g)) / n;
    int stopped = 0, withSamples = 0;
    for (int i = 0; termination_ && i < n; ++i) {
        if (t.tileFirst[std::size_t(i)] > t.tileLast[std::size_t(i)]) continue;
        ++withSamples;
        stopped += gpu_->stopped(i);
    }
    terminatedFraction_ = withSamples ? double(stopped) / withSamples : 0.0;
}

void SlabPass::updateTermination(FrameTargets& t) {
    const std::size_t n = lastMask_.size();
    open_.resize(n);
    // The last chunk's marks are visible: the generation between the two chunks issued the
    // barrier (HaloPasses::generation). Read before it, llvmpipe returned an earlier chunk's
    // marks and stopped tiles still open (TileTermination: 0.65 against the bound 0.005).
    ctx_->waits.readBuffer(t.openTiles.id(), 0, GLsizeiptr(n * sizeof(std::uint32_t)), open_.data());
    glClearNamedBufferData(t.openTiles.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    if (opaque_.size() != n) opaque_.assign(n, 0);
    const int tx = t.tilesX, ty = t.tilesY, T = kGenerationTile;
    const ScreenRect& r = ctx_->rect;  // a tile must lie inside it: outside, no pixel is drawn
    bool changed = false;
    for (int y = 0; y < ty; ++y)
        for (int x = 0; x < tx; ++x) {
            const std::size_t i = std::size_t(y) * tx + x;
            if (!lastMask_[i] || open_[i] || opaque_[i]) continue;
            if (x * T < r.x0 || y * T < r.y0 || std::min(t.width(), (x + 1) * T) > r.x1 ||
                std::min(t.height(), (y + 1) * T) > r.y1)
                continue;
            opaque_[i] = 1;
            changed = true;
        }
    if (!changed) return;
    // Stopped: every tile within the reach opaque (beyond the frame's edge there are no pixels
    // to change): the tiles no open one is within the reach of.
    std::vector<std::uint8_t> notOpaque(n);
    for (std::size_t i = 0; i < n; ++i) notOpaque[i] = !opaque_[i];
    stopped_ = dilateTiles(notOpaque, tx, ty, terminationReach_);
    int stoppedCount = 0, withSamples = 0;
    for (std::size_t i = 0; i < n; ++i) {
        stopped_[i] = !stopped_[i];
        if (t.tileFirst[i] > t.tileLast[i]) continue;
        ++withSamples;
        stoppedCount += stopped_[i];
    }
    terminatedFraction_ = withSamples ? double(stoppedCount) / withSamples : 0.0;
}

} // namespace halo::pipeline
