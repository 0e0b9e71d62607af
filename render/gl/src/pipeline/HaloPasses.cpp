#include "pipeline/HaloPasses.h"

#include "halo/Error.h"
#include "halo/GlBindings.h"
#include "pipeline/Uniforms.h"

#include <algorithm>

namespace halo::pipeline {

std::vector<std::string> groupDefines(int groups) {
    std::vector<std::string> d = {"HALO_GROUPS " + std::to_string(groups)};
    if (groups > 1) d.push_back("HALO_LAYERED");
    return d;
}

void HaloPasses::begin(PassContext& ctx, FrameTargets& targets, const FramePlan& plan, bool fullGeneration,
                       GpuTileLists* gpuLists) {
    ctx_ = &ctx;
    targets_ = &targets;
    plan_ = &plan;
    lastQuery_ = 0;
    generated_ = generations_ = skipped_ = 0;
    tileSum_ = 0;
    limited_ = limitedGeneration(plan, fullGeneration, gpuLists != nullptr);
    gpu_ = limited_ ? gpuLists : nullptr;
    gpuBarrier_ = gpuLists != nullptr;
    if (gpu_) {  // pass i draws GPU list kGen + i
        genDraw_.resize(std::size_t(plan.field.passes) + 1);
        // A reduced field's passes draw its own tiles, over the field in whole tiles.
        const bool scaled = plan.field.scaled();
        for (std::size_t i = 0; i < genDraw_.size(); ++i)
            genDraw_[i].useList(*gpu_, GpuTileLists::kGen + int(i), scaled ? gpu_->fieldPaddedWidth() : 0,
                                scaled ? gpu_->fieldPaddedHeight() : 0);
    }
    ring_.assign(std::size_t(std::max(0, plan.lag)), TileMask(std::size_t(targets.tilesX * targets.tilesY), 0));
    ringChunk_.assign(ring_.size(), 0);
    tiles_ = TileSet{};
    tilesMask_.assign(std::size_t(targets.tilesX * targets.tilesY), 0);
    HaloValues opacity{}, spread{};
    for (int j = 0; j < kMaxHalos; ++j) {
        opacity[j] = plan.halos[j].opacityScale;
        spread[j] = plan.halos[j].spread;
    }
    spread_ = perGroup(spread, plan.groups);
    const std::vector<std::string> groups = groupDefines(plan.groups);
    std::vector<std::string> defs = groups;
    defs.push_back("EMI_MASK " + std::to_string(plan.emissiveMask));
    defs.push_back("ACTIVE_MASK " + std::to_string(plan.emissiveMask | plan.occlusiveMask));
    if (plan.anyDepthFade) defs.push_back("DEPTH_FADE");
    if (plan.field.scaled()) defs.push_back("FIELD_SCALED");
    updateFilters_ = (plan.filterMask & plan.emissiveMask) != 0;
    if (updateFilters_) defs.push_back("PROFILE_FILTER");
    defs.push_back("FILTER_MASK " + std::to_string(plan.filterMask));
    if (plan.lagBlend > 0 && plan.lag > 0) defs.push_back("LAG_BLEND");
    update_ = ctx.shaders.program("fullscreen.vert", "halo_update.frag", defs);
    updateTiles_ = limited_ ? ctx.shaders.program("tiles.vert", "halo_update.frag", defs) : 0;
    // A limited update with the profile filter in two passes (apply), where the GL has the unit.
    GLint units = 0;
    glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
    twoStep_ = limited_ && updateFilters_ && units > kUnitAccumulatedNew;
    updateNew_ = updateComposite_ = 0;
    if (twoStep_) {
        std::vector<std::string> d1 = defs, d2 = defs;
        d1.push_back("UPDATE_STEP 1");
        d2.push_back("UPDATE_STEP 2");
        updateNew_ = ctx.shaders.program("tiles.vert", "halo_update.frag", d1);
        updateComposite_ = ctx.shaders.program("tiles.vert", "halo_update.frag", d2);
    }
    for (GLuint prog : {update_, updateTiles_, updateNew_, updateComposite_}) {
        if (!prog) continue;
        const Uniforms u{prog};
        u.v4s("uOpacityScale", perGroup(opacity, kMaxHaloGroups));
        u.f("uFieldScale", plan.field.scale());
        if (!plan.anyDepthFade) continue;
        glm::vec3 far[kMaxHalos] = {};
        for (int j = 0; j < kMaxHalos; ++j) far[j] = glm::vec3(plan.halos[j].params.depthFade.farColor);
        glProgramUniform3fv(prog, u.loc("uFarColor"), kMaxHalos, &far[0][0]);
    }
    if (limited_) return;  // the slab pass merges its own seeds
    merge_ = ctx.shaders.program("tiles.vert", "halo_merge.frag", groups);
    Uniforms{merge_}.i("uTilesX", targets.tilesX);
    while (int(queries_.size()) < plan.chunks) {
        GLuint q = 0;
        glCreateQueries(GL_SAMPLES_PASSED, 1, &q);
        queries_.emplace_back(q);
    }
}

void HaloPasses::merge(int g, const TileDraw* tiles) {
    if (limited_) return;  // the slab pass merged its seeds (SlabPass, mergeSeeds)
    FrameTargets& t = *targets_;
    glTextureBarrier();
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.mergeFbo.id());
    glBindTextureUnit(kUnitChunkSeed, t.seedChunk.id());
    glBindTextureUnit(kUnitSeed, t.seed.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBufferDirtyTiles, t.dirtyTiles.id());
    lastQuery_ = queries_[g].id();
    glBeginQuery(GL_SAMPLES_PASSED, lastQuery_);
    if (tiles) {
        tiles->draw(merge_, ctx_->vao.id());
        ++ctx_->passes;
    }
    glEndQuery(GL_SAMPLES_PASSED);
    glTextureBarrier();
}

GLuint HaloPasses::generate(PassContext& ctx, FrameTargets& t, GLuint seed, int n, const std::vector<glm::vec4>& spread,
                            const std::vector<TileDraw>* tiles) {
    const HaloFieldLayout& field = t.fieldLayout();
    if (n > int(t.spread.size())) throw RenderError("halo generation: " + std::to_string(n) + " passes, targets for " +
                                                    std::to_string(t.spread.size()));
    const char* vert = tiles ? "tiles.vert" : "fullscreen.vert";
    auto draw = [&](GLuint prog, int pass) {
        if (!tiles) return ctx.draw(prog);
        (*tiles)[std::size_t(pass)].draw(prog, ctx.vao.id());
        ++ctx.passes;
    };
    const std::vector<std::string> groups = groupDefines(t.groups());
    std::vector<std::string> gradDefs = groups;
    if (field.scaled()) gradDefs.push_back("FIELD_SCALED");
    const GLuint gp = ctx.shaders.program(vert, "halo_gradient.frag", gradDefs);
    Uniforms{gp}.i("uScaleQ64", field.scaleQ64);
    Uniforms{gp}.i2("uFieldMax", {field.width - 1, field.height - 1});
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.gradFbo.id());
    glBindTextureUnit(kUnitSeed, seed);
    draw(gp, 0);
    GLuint prev = t.h0.id();
    // Whole steps (at and above the reference size) keep the plain 3x3 program; a fractional
    // step (stepScale < 1) reads its nine taps linearly through a sampler with a zero border
    // (the CPU sums the same reads as integer taps, spreadTaps).
    const bool fractional = field.stepScale != 1.0;
    std::vector<std::string> spreadDefs = groups;
    if (fractional) spreadDefs.push_back("SPREAD_FRACTIONAL");
    const GLuint sp = ctx.shaders.program(vert, "halo_spread.frag", spreadDefs);
    const Uniforms u{sp};
    u.v4s("uSpread", spread);
    if (fractional) {
        if (!ctx.spreadSampler.id()) ctx.spreadSampler = gl::createLinearZeroBorderSampler();
        glBindSampler(kUnitSpreadIn, ctx.spreadSampler.id());
    }
    glBindTextureUnit(kUnitH0, t.h0.id());
    // A limited generation: pass i writes its own target, so every H_i stays that of the
    // current S outside what it redraws. A whole-field one ping-pongs between two (fewer
    // images to stream through the caches).
    for (int i = 1; i <= n; ++i) {
        const std::size_t k = tiles || t.spread.size() < 2 ? std::size_t(i - 1) : std::size_t((i - 1) & 1);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.spreadFbo[k].id());
        glBindTextureUnit(kUnitSpreadIn, prev);
        if (fractional) u.f("uStep", float(field.step(i)));
        else u.i("uStepPx", 1 << (n - i));
        draw(sp, i);
        prev = t.spread[k].id();
    }
    if (fractional) glBindSampler(kUnitSpreadIn, 0);
    return prev;
}

void HaloPasses::copyRects(GLuint from, GLuint to, const std::vector<ScreenRect>& rects) const {
    const int layers = targets_->groups();
    const GLenum target = targets_->haloTarget();
    for (const ScreenRect& r : rects)
        glCopyImageSubData(from, target, 0, r.x0, r.y0, 0, to, target, 0, r.x0, r.y0, 0, r.width(), r.height(), layers);
}

// `tiles` null: the whole rectangle, ping-pong. Otherwise only those tiles, the colour and A in
// place (each pixel reads and writes only its own texel, after a barrier), except where the
// update's profile filter reads A's neighbours as they were: then A into the other image and
// copied back.
void HaloPasses::apply(GLuint field, GLuint next, const TileSet* tiles, int chunk, int list) {
    FrameTargets& t = *targets_;
    if (tiles && tiles->rects.empty()) return;  // skipped generations: the fields are the last ones
    const bool limited = tiles || list >= 0;
    for (GLuint prog : {limited ? updateTiles_ : update_, limited ? updateNew_ : 0u, limited ? updateComposite_ : 0u}) {
        if (!prog) continue;
        const Uniforms u{prog};
        if (plan_->anyDepthFade) {
            u.v4s("uFade", perGroup(plan_->depthFadeStrengths(chunk), plan_->groups));
            u.v4s("uFarMix", perGroup(plan_->depthFadeColorMixes(chunk), plan_->groups));
        }
        if (plan_->lagBlend > 0) u.f("uBlend", next ? float(plan_->lagBlend) : 0.0f);
    }
    glBindTextureUnit(kUnitField, field);
    glBindTextureUnit(kUnitFieldNext, next ? next : field);
    glBindTextureUnit(kUnitAccumulated, t.acc[t.ai].id());
    glBindTextureUnit(kUnitColor, t.color[t.ci].id());
    glBindTextureUnit(kUnitSeedReduced, t.seedReduced.id());  // the mask the gradient pass made
    // Without emissive halos the update leaves the colour alone and writes A only.
    const bool emissive = plan_->emissiveMask != 0;
    if (list >= 0) updateDraw_.useList(*gpu_, list);
    else if (tiles) updateDraw_.upload(*tiles);
    auto copyBack = [&] {  // the drawn tiles of the other A image into this one
        if (list >= 0) gpu_->copyTiles(t.acc[1 - t.ai].id(), t.accFbo[t.ai].id(), list);
        else copyRects(t.acc[1 - t.ai].id(), t.acc[t.ai].id(), tiles->rects);
    };
    if (!limited) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, (emissive ? t.updateFbo[1 - t.ai][1 - t.ci] : t.accFbo[1 - t.ai]).id());
        ctx_->draw(update_);
        t.ai = 1 - t.ai;
        if (emissive) t.ci = 1 - t.ci;
    } else if (twoStep_) {
        // Two passes: the new A into the other image, then the composite from both. Outside
        // these tiles the two images hold the same A (each update copies its tiles back, and
        // the frame starts with both cleared), which is the new A there too: the update changes
        // A only within its tiles. So step 2 reads the new A at every neighbour it needs.
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.accFbo[1 - t.ai].id());
        glTextureBarrier();
        updateDraw_.draw(updateNew_, ctx_->vao.id());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.colorFbo[t.ci].id());
        glBindTextureUnit(kUnitAccumulatedNew, t.acc[1 - t.ai].id());
        glTextureBarrier();
        updateDraw_.draw(updateComposite_, ctx_->vao.id());
        ctx_->passes += 2;
        copyBack();
    } else {
        // A in place unless the profile filter reads its neighbours as they were: then into the
        // other image and copied back.
        const int a = updateFilters_ ? 1 - t.ai : t.ai;
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, (emissive ? t.updateFbo[a][t.ci] : t.accFbo[a]).id());
        glTextureBarrier();
        updateDraw_.draw(updateTiles_, ctx_->vao.id());
        ++ctx_->passes;
        if (updateFilters_) copyBack();
    }
    ctx_->mark(&StageTimes::update);
}

// 64-bit words a row of marks takes in markRows_.
namespace {
int markWords(const FrameTargets& t) { return (t.marksX() + 63) / 64; }
} // namespace

// The marks (squares of kSeedMark pixels) grown by the reach at their own precision, then each
// tile that holds a grown mark: with marks a whole tile, a reach of 9 pixels grew two tiles. The
// marks are rows of bits (markRows_), grown along a row by shifts and across rows by ORs: the
// CPU waits on this between the slab and the generation (as bytes it cost 0.3 ms a generation,
// three times the tiles' own).
TileMask HaloPasses::grownTiles(int reach) const {
    const FrameTargets& t = *targets_;
    const int my = t.marksY(), r = kGenerationTile / kSeedMark, words = markWords(t);
    const int g = (reach + kSeedMark - 1) / kSeedMark;
    std::vector<std::uint64_t> rows(markRows_);
    for (int y = 0; y < my; ++y) {
        std::uint64_t* row = &rows[std::size_t(y) * words];
        for (int k = 0; k < g; ++k) {  // one mark further along the row each time
            std::uint64_t carryL = 0;  // the bit shifted out of the word before
            for (int w = 0; w < words; ++w) {
                const std::uint64_t was = row[w];
                const std::uint64_t carryR = w + 1 < words ? row[w + 1] << 63 : 0;  // not yet changed
                row[w] = was | (was << 1) | carryL | (was >> 1) | carryR;
                carryL = was >> 63;
            }
        }
    }
    TileMask tiles(std::size_t(t.tilesX * t.tilesY), 0);
    std::vector<std::uint64_t> band(std::size_t(words), 0);
    for (int ty = 0; ty < t.tilesY; ++ty) {
        std::fill(band.begin(), band.end(), 0);
        for (int y = std::max(0, r * ty - g); y <= std::min(my - 1, r * ty + r - 1 + g); ++y)
            for (int w = 0; w < words; ++w) band[std::size_t(w)] |= rows[std::size_t(y) * words + w];
        for (int tx = 0; tx < t.tilesX; ++tx)
            for (int x = r * tx; x < r * tx + r; ++x)
                if ((band[std::size_t(x >> 6)] >> (x & 63)) & 1) {
                    tiles[std::size_t(ty) * t.tilesX + tx] = 1;
                    break;
                }
    }
    return tiles;
}

TileSet HaloPasses::tileSet(const TileMask& mask) const {
    const FrameTargets& t = *targets_;
    return tileRuns(mask, t.tilesX, t.tilesY, t.width(), t.height());
}

// A field mixed with the next one changes A only where either changed: outside both tile sets
// the two fields equal the two applied last time, and S only grew (docs/halo-pipeline.md).
void HaloPasses::applySlot(int slot, GLuint next, const TileMask* nextTiles, int chunk) {
    TileSet drawn;
    if (limited_) {
        TileMask m = ring_[std::size_t(slot)];
        if (nextTiles) markAlso(m, *nextTiles);
        drawn = tileSet(m);
    }
    apply(targets_->pending[std::size_t(slot)].id(), next, limited_ ? &drawn : nullptr, chunk);
}

bool HaloPasses::buildTiles() {
    FrameTargets& t = *targets_;
    const int n = t.marksX() * t.marksY();
    dirty_.resize(std::size_t(n));
    ctx_->waits.readBuffer(t.dirtyTiles.id(), 0, GLsizeiptr(sizeof(std::uint32_t)) * n, dirty_.data());
    glClearNamedBufferData(t.dirtyTiles.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    tiles_ = TileSet{};
    std::fill(tilesMask_.begin(), tilesMask_.end(), 0);
    if (std::none_of(dirty_.begin(), dirty_.end(), [](std::uint32_t d) { return d != 0; })) return false;
    if (plan_->field.scaled()) {
        buildTilesScaled();
        return true;
    }
    const int mx = t.marksX(), words = markWords(t);
    markRows_.assign(std::size_t(t.marksY()) * words, 0);
    for (int y = 0; y < t.marksY(); ++y)
        for (int x = 0; x < mx; ++x)
            if (dirty_[std::size_t(y) * mx + x]) markRows_[std::size_t(y) * words + (x >> 6)] |= std::uint64_t(1) << (x & 63);
    // A seed that changed at a pixel changes H0 within 1 pixel and H_i within 1 + the steps of
    // passes 1..i (2^(N-1), ..., 2^(N-i)), so H_N within 2^N pixels: pass i redraws the tiles
    // within its own reach. The update reads the field and A one pixel further (the profile
    // filter), so it redraws the tiles within 2^N + 1 pixels (and the depth window keeps those).
    const int passes = plan_->field.passes;
    genDraw_.resize(std::size_t(passes) + 1);
    int reach = 1, lastGrow = -1;
    TileSet set;
    for (int i = 0; i <= passes; ++i) {
        if (i > 0) reach += 1 << (passes - i);
        const int grow = (reach + kSeedMark - 1) / kSeedMark;
        if (grow != lastGrow) set = tileSet(grownTiles(reach));  // passes of the same reach in marks share it
        lastGrow = grow;
        genDraw_[std::size_t(i)].upload(set);
    }
    tileSum_ += double(set.tiles) / (t.tilesX * t.tilesY);
    tilesMask_ = grownTiles(reach + 1);
    tiles_ = (reach + 1 + kSeedMark - 1) / kSeedMark == lastGrow ? set : tileSet(tilesMask_);
    return true;
}

void HaloPasses::generation() {
    FrameTargets& t = *targets_;
    // The last chunk's marks made visible to the CPU's reads after it (GL 4.5, 7.13.2): the seed
    // marks (buildTiles) and tile termination's (SlabPass::updateTermination, before the next
    // chunk). One barrier a chunk: on llvmpipe each drains the queue, and a second one, for the
    // termination's read alone, cost 13-18% of a halo frame.
    // With GPU tile lists the compute passes read them (GpuTileLists), and the same barrier
    // serves.
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | (gpuBarrier_ ? GL_SHADER_STORAGE_BARRIER_BIT : 0u));
    const HaloFieldLayout& layout = plan_->field;
    const bool scaled = layout.scaled();
    GLuint field = t.lastField;
    const int lag = plan_->lag;
    if (gpu_) {
        // The depth window's lists from the tiles' history (bit k: in the update's list k
        // generations ago): the slot applied now holds generation generated_ - lag, mixed with
        // the next one (or, with one slot, this one); a mixed slot is written where any of the
        // last lag generations drew (see the CPU path below).
        const bool blend = plan_->lagBlend > 0;
        glm::ivec2 applyBits(-1);
        if (lag > 0 && generated_ >= lag) applyBits = !blend ? glm::ivec2(lag, -1) : lag > 1 ? glm::ivec2(lag, lag - 1) : glm::ivec2(1, 0);
        buildTilesGpu(applyBits, lag == 0 ? 0 : blend ? lag : 1);
        // No mark: every list is empty, and the passes draw nothing (skipped, counted on the GPU).
        if (scaled) fieldViewport();
        field = generate(*ctx_, t, t.seed.id(), layout.passes, spread_, &genDraw_);
        if (scaled) ctx_->frameState();
    } else if (limited_) {
        if (buildTiles()) {
            if (scaled) fieldViewport();
            field = generate(*ctx_, t, t.seed.id(), layout.passes, spread_, &genDraw_);
            if (scaled) ctx_->frameState();
        } else {
            ++skipped_;
        }  // S did not grow: every H_i is still that of S
    } else {
        field = fullGeneration(scaled);
    }
    t.lastField = field;
    ++generations_;
    ctx_->mark(&StageTimes::generation);
    if (lag == 0) {
        apply(field, 0, limited_ && !gpu_ ? &tiles_ : nullptr, generated_, gpu_ ? GpuTileLists::kUpdate : -1);
    } else if (gpu_) {
        ringGpu(field);
    } else {
        // The ring: slot g % lag holds the field of generation g until generation g + lag, when
        // it is applied mixed with generation g + 1's (the next slot's; with one slot, the field
        // just made). A limited generation writes a slot only where the field can differ from
        // the one it replaces, and keeps the list of its own tiles.
        const int slot = generated_ % lag, nextSlot = (generated_ + 1) % lag;
        const bool blend = plan_->lagBlend > 0;
        if (generated_ >= lag) {
            if (!blend) applySlot(slot, 0, nullptr, ringChunk_[std::size_t(slot)]);
            else if (lag > 1) applySlot(slot, t.pending[nextSlot].id(), &ring_[std::size_t(nextSlot)], ringChunk_[std::size_t(slot)]);
            else applySlot(slot, field, &tilesMask_, ringChunk_[std::size_t(slot)]);
        }
        ringChunk_[std::size_t(slot)] = generated_;
        if (limited_) {
            // Mixed, a slot must hold its whole field: it differs from the one it replaces
            // (generation g - lag) within the tiles of generations g - lag + 1 .. g.
            TileMask written = tilesMask_;
            for (int s = 0; blend && s < lag; ++s)
                if (s != slot) markAlso(written, ring_[std::size_t(s)]);
            copyRects(field, t.pending[slot].id(), fieldRects(blend ? tileSet(written).rects : tiles_.rects));
            ring_[std::size_t(slot)] = tilesMask_;
        } else {
            glCopyImageSubData(field, t.haloTarget(), 0, 0, 0, 0, t.pending[slot].id(), t.haloTarget(), 0, 0, 0, 0,
                               layout.width, layout.height, t.groups());
        }
        ctx_->mark(&StageTimes::depthWindow);
    }
    ++generated_;
}

GLuint HaloPasses::fullGeneration(bool scaled) {
    FrameTargets& t = *targets_;
    const HaloFieldLayout& layout = plan_->field;
    // The field depends on S alone: skipped (conditional rendering on the last merge's query,
    // no wait on the CPU) when that merge did not grow S.
    if (lastQuery_) glBeginConditionalRender(lastQuery_, GL_QUERY_WAIT);
    if (scaled) fieldViewport();
    const GLuint field = generate(*ctx_, t, t.seed.id(), layout.passes, spread_);
    if (lastQuery_) glEndConditionalRender();
    if (scaled) ctx_->frameState();
    tileSum_ += 1.0;
    return field;
}

void HaloPasses::fieldViewport() const {
    const HaloFieldLayout& layout = plan_->field;
    const ScreenRect& r = ctx_->rect;
    glViewport(0, 0, layout.width, layout.height);
    const int q = layout.scaleQ64;
    const int fx0 = firstFieldPixelOf(r.x0, q), fy0 = firstFieldPixelOf(r.y0, q);
    glScissor(fx0, fy0, lastFieldPixelOf(std::max(r.x0, r.x1 - 1), q) - fx0 + 2,
              lastFieldPixelOf(std::max(r.y0, r.y1 - 1), q) - fy0 + 2);
}

// Frame pixel p reads the field bilinearly at u = (p + 0.5) 64 / q field pixels: texels
// floor(u - 0.5) and the next, so a frame rect [x0, x1) reads within [x0 64/q - 1, x1 64/q + 2).
std::vector<ScreenRect> HaloPasses::fieldRects(const std::vector<ScreenRect>& rects) const {
    const HaloFieldLayout& L = plan_->field;
    const int q = L.scaleQ64;
    if (q == 64) return rects;
    std::vector<ScreenRect> out;
    out.reserve(rects.size());
    for (const ScreenRect& r : rects) {
        ScreenRect f;
        f.x0 = std::max(0, r.x0 * 64 / q - 1);
        f.y0 = std::max(0, r.y0 * 64 / q - 1);
        f.x1 = std::min(L.width, r.x1 * 64 / q + 2);
        f.y1 = std::min(L.height, r.y1 * 64 / q + 2);
        if (f.x1 > f.x0 && f.y1 > f.y0) out.push_back(f);
    }
    return out;
}

// A reduced field: the frame pixels of a mark's row run overlap field pixels
// firstFieldPixelOf(x0) .. lastFieldPixelOf(x1), whose box-filtered seeds the gradient reads (a
// frame pixel straddling two field pixels counts in both); from there the passes' reach is that
// of buildTiles in field pixels, on tiles of kGenerationTile field pixels. The update redraws
// the frame tiles whose bilinear reads of the field (and of the reduced S) meet H_N's reach,
// one frame pixel further for the profile filter. Conservative bounds: any tile more only
// redraws values of the same S.
void HaloPasses::buildTilesScaled() {
    const FrameTargets& t = *targets_;
    const HaloFieldLayout& L = plan_->field;
    const int q = L.scaleQ64, T = kGenerationTile, mx = t.marksX();
    const int ftx = (L.width + T - 1) / T, fty = (L.height + T - 1) / T;
    struct Span { int x0, x1, y0, y1; };  // field pixels, inclusive
    std::vector<Span> spans;
    for (int y = 0; y < t.marksY() && y * kSeedMark < t.height(); ++y) {
        const int y0 = y * kSeedMark, y1 = std::min(t.height(), y0 + kSeedMark) - 1;
        for (int x = 0; x < mx; ++x) {
            if (!dirty_[std::size_t(y) * mx + x]) continue;
            const int first = x;
            while (x + 1 < mx && dirty_[std::size_t(y) * mx + x + 1]) ++x;
            const int x0 = first * kSeedMark, x1 = std::min(t.width(), (x + 1) * kSeedMark) - 1;
            if (x0 > x1) continue;
            spans.push_back({firstFieldPixelOf(x0, q), lastFieldPixelOf(x1, q), firstFieldPixelOf(y0, q),
                             lastFieldPixelOf(y1, q)});
        }
    }
    auto mark = [](TileMask& m, int stride, int x0, int x1, int y0, int y1, int tile) {
        for (int ty = y0 / tile; ty <= y1 / tile; ++ty)
            for (int tx = x0 / tile; tx <= x1 / tile; ++tx) m[std::size_t(ty) * stride + tx] = 1;
    };
    auto fieldTiles = [&](int reach) {
        TileMask m(std::size_t(ftx * fty), 0);
        for (const Span& s : spans)
            mark(m, ftx, std::max(0, s.x0 - reach), std::min(L.width - 1, s.x1 + reach), std::max(0, s.y0 - reach),
                 std::min(L.height - 1, s.y1 + reach), T);
        return tileRuns(m, ftx, fty, L.width, L.height);
    };
    const int passes = L.passes;
    genDraw_.resize(std::size_t(passes) + 1);
    int reach = 1;
    TileSet set;
    for (int i = 0; i <= passes; ++i) {
        if (i > 0) reach += 1 << (passes - i);
        set = fieldTiles(reach);
        genDraw_[std::size_t(i)].upload(set);
    }
    tileSum_ += double(set.tiles) / (ftx * fty);
    // Frame pixel p reads field texels floor((p + 0.5) 64 / q - 0.5) and the next: it meets
    // field pixels [F0, F1] for p in about [(F0 - 0.5) q/64 - 0.5, (F1 + 1.5) q/64 - 0.5).
    auto framePixel = [&](int f, bool last) {
        return last ? ((f + 2) * q + 63) / 64 + 2 : ((f - 1) * q) / 64 - 2;
    };
    tilesMask_.assign(std::size_t(t.tilesX * t.tilesY), 0);
    for (const Span& s : spans) {
        const int f0x = std::max(0, s.x0 - reach), f1x = std::min(L.width - 1, s.x1 + reach);
        const int f0y = std::max(0, s.y0 - reach), f1y = std::min(L.height - 1, s.y1 + reach);
        mark(tilesMask_, t.tilesX, std::max(0, framePixel(f0x, false)), std::min(t.width() - 1, framePixel(f1x, true)),
             std::max(0, framePixel(f0y, false)), std::min(t.height() - 1, framePixel(f1y, true)), T);
    }
    tiles_ = tileSet(tilesMask_);
}

void HaloPasses::finish() {
    if (!plan_->emissiveMask) return;
    generation();
    const int lag = plan_->lag;
    for (int g = std::max(0, generated_ - lag); lag > 0 && g < generated_; ++g) {
        const bool mixed = plan_->lagBlend > 0 && g + 1 < generated_;  // the last alone
        const int nextSlot = (g + 1) % lag;
        if (gpu_) {  // slot g % lag holds generation g: history bit generated_ - 1 - g
            const int list = GpuTileLists::kFinish + g % GpuTileLists::kFinishLists, bit = generated_ - 1 - g;
            gpu_->historyList(list, {bit, mixed ? bit - 1 : -1});
            apply(targets_->pending[std::size_t(g % lag)].id(), mixed ? targets_->pending[nextSlot].id() : 0, nullptr, g, list);
        } else if (mixed) applySlot(g % lag, targets_->pending[nextSlot].id(), &ring_[std::size_t(nextSlot)], g);
        else applySlot(g % lag, 0, nullptr, g);
    }
}

int HaloPasses::skippedGenerations() const {
    if (limited_) return skipped_;
    // The generation after chunk g is the one its query gates; the last chunk's gates only the
    // emissive halos' final generation. Read together, after the frame's glFinish: one wait.
    const int n = plan_->emissiveMask ? plan_->chunks : plan_->chunks - 1;
    std::vector<GLuint> ids(std::size_t(std::max(0, n))), any(ids.size(), 1);
    for (std::size_t g = 0; g < ids.size(); ++g) ids[g] = queries_[g].id();
    ctx_->waits.queryResults(ids.data(), n, any.data());
    return int(std::count(any.begin(), any.end(), 0u));
}

void HaloPasses::finishFrame() {
    if (!gpu_) return;
    skipped_ = 0;
    tileSum_ = 0;
    for (int k = 0; k < generations_; ++k) {
        const std::uint32_t tiles = gpu_->generationTiles(k);
        skipped_ += tiles == 0;
        tileSum_ += double(tiles) / std::max(1, gpu_->fieldTiles());  // a reduced field's own tiles
    }
}

// A limited generation's step of the depth window with GPU tile lists: the lists are those of
// buildTilesGpu; the same fields over the same tiles as the CPU path's ring (generation).
void HaloPasses::ringGpu(GLuint field) {
    FrameTargets& t = *targets_;
    const int lag = plan_->lag, slot = generated_ % lag, nextSlot = (generated_ + 1) % lag;
    if (generated_ >= lag) {
        const GLuint next = plan_->lagBlend <= 0 ? 0u : lag > 1 ? t.pending[std::size_t(nextSlot)].id() : field;
        apply(t.pending[std::size_t(slot)].id(), next, nullptr, ringChunk_[std::size_t(slot)], GpuTileLists::kApply);
    }
    ringChunk_[std::size_t(slot)] = generated_;
    gpu_->copyTiles(field, t.pendingFbo[std::size_t(slot)].id(), GpuTileLists::kWrite, plan_->field.scaled());
    ctx_->mark(&StageTimes::depthWindow);
}

void HaloPasses::buildTilesGpu(glm::ivec2 applyBits, int writeBits) {
    // Pass i's reach as in buildTiles, in marks (kSeedMark pixels) rounded up; for a reduced
    // field in field pixels (buildTilesScaled).
    const int passes = plan_->field.passes;
    const bool scaled = plan_->field.scaled();
    std::vector<int> grow;
    int reach = 1;
    for (int i = 0; i <= passes; ++i) {
        if (i > 0) reach += 1 << (passes - i);
        grow.push_back(scaled ? reach : (reach + kSeedMark - 1) / kSeedMark);
    }
    if (scaled) gpu_->generationListsScaled(grow, applyBits, writeBits, generations_);
    else gpu_->generationLists(grow, (reach + 1 + kSeedMark - 1) / kSeedMark, applyBits, writeBits, generations_);
}

} // namespace halo::pipeline
