#include "pipeline/GpuTileLists.h"

#include "halo/Error.h"
#include "pipeline/Uniforms.h"

#include <algorithm>
#include <string>

namespace halo::pipeline {

namespace {
constexpr int kGroupSize = 64;  // tile_lists.comp's local size
// The shader storage a list's stage writes, made visible to the draws and stages after it and
// ordered before the clears of the counts (resetCount).
constexpr GLbitfield kListBarrier = GL_COMMAND_BARRIER_BIT | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT |
                                    GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT;

gl::Buffer makeBuffer(std::size_t bytes) {
    GLuint b = 0;
    glCreateBuffers(1, &b);
    glNamedBufferData(b, GLsizeiptr(std::max<std::size_t>(bytes, 16)), nullptr, GL_DYNAMIC_COPY);
    return gl::Buffer(b);
}
} // namespace

bool GpuTileLists::supported(int width, int height, int passes, int lag) {
    GLfloat sizes[2] = {1, 1};
    glGetFloatv(GL_POINT_SIZE_RANGE, sizes);
    GLint view[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, view);
    const int px = (width + kGenerationTile - 1) / kGenerationTile * kGenerationTile;
    const int py = (height + kGenerationTile - 1) / kGenerationTile * kGenerationTile;
    return sizes[1] >= float(kGenerationTile) && px <= view[0] && py <= view[1] && passes <= kMaxTilePasses &&
           lag <= kMaxLag;
}

void GpuTileLists::begin(PassContext& ctx, FrameTargets& t, int chunks, int lag) {
    ctx_ = &ctx;
    targets_ = &t;
    const bool grid = t.tilesX != tilesX_ || t.tilesY != tilesY_;
    tilesX_ = t.tilesX;
    tilesY_ = t.tilesY;
    tiles_ = tilesX_ * tilesY_;
    chunks_ = chunks;
    const HaloFieldLayout& field = t.fieldLayout();
    fieldTilesX_ = (field.width + kGenerationTile - 1) / kGenerationTile;
    fieldTilesY_ = (field.height + kGenerationTile - 1) / kGenerationTile;
    // A reduced field's stages index its tiles by the frame's columns and fill lists of the
    // frame's capacity: the field is no larger than the frame (haloFieldLayout).
    if (fieldTilesX_ > tilesX_ || fieldTilesY_ > tilesY_)
        throw RenderError("GPU tile lists: halo field " + std::to_string(field.width) + "x" + std::to_string(field.height) +
                          " larger than the frame's tiles");
    histWords_ = (lag + 2 + 31) / 32;  // bits 0 .. lag + 1
    const std::size_t marks = std::size_t(t.marksX()) * t.marksY();
    const std::size_t stateWords = std::size_t(5 + histWords_) * tiles_ + marks;
    const std::size_t statsWords = std::size_t(tiles_) + std::size_t(2 * chunks + 2);
    if (grid || !commands_) {
        commands_ = makeBuffer(std::size_t(kLists) * 4 * sizeof(std::uint32_t));
        points_ = makeBuffer(std::size_t(kLists) * tiles_ * 2 * sizeof(float));
        vao_ = gl::createVertexArray();
        glVertexArrayVertexBuffer(vao_.id(), 0, points_.id(), 0, 2 * sizeof(float));
        glEnableVertexArrayAttrib(vao_.id(), 0);
        glVertexArrayAttribFormat(vao_.id(), 0, 2, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(vao_.id(), 0, 0);
        stateWords_ = statsWords_ = 0;
    }
    if (stateWords > stateWords_) {
        state_ = makeBuffer(stateWords * sizeof(std::uint32_t));
        stateWords_ = stateWords;
    }
    if (statsWords > statsWords_) {
        statsBuf_ = makeBuffer(statsWords * sizeof(std::uint32_t));
        statsWords_ = statsWords;
    }
    // Every list empty, drawing from its own stretch of the points.
    std::vector<std::uint32_t> cmds(std::size_t(kLists) * 4, 0);
    for (int l = 0; l < kLists; ++l) {
        cmds[std::size_t(l) * 4 + 1] = 1;
        cmds[std::size_t(l) * 4 + 2] = std::uint32_t(l * tiles_);
    }
    glNamedBufferSubData(commands_.id(), 0, GLsizeiptr(cmds.size() * sizeof(std::uint32_t)), cmds.data());
    glClearNamedBufferData(state_.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    glClearNamedBufferData(statsBuf_.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    ranges_.resize(std::size_t(tiles_) * 2);
    for (int i = 0; i < tiles_; ++i) {
        ranges_[std::size_t(i) * 2] = t.tileFirst[std::size_t(i)];
        ranges_[std::size_t(i) * 2 + 1] = t.tileLast[std::size_t(i)];
    }
    glNamedBufferSubData(state_.id(), GLintptr(3 * std::size_t(tiles_) * sizeof(std::uint32_t)),
                         GLsizeiptr(ranges_.size() * sizeof(std::int32_t)), ranges_.data());
    stats_.clear();
}

GLuint GpuTileLists::stage(const char* name) {
    const GLuint prog = ctx_->shaders.compute("tile_lists.comp", {std::string("STAGE ") + name});
    commonUniforms(prog);
    return prog;
}

void GpuTileLists::commonUniforms(GLuint prog) const {
    const Uniforms u{prog};
    u.i("uTilesX", tilesX_);
    u.i("uTilesY", tilesY_);
    u.i("uCapacity", tiles_);
    u.v2("uPointScale", {2.0 / paddedWidth(), 2.0 / paddedHeight()});
    u.i("uHistWords", histWords_);
}

void GpuTileLists::bindBuffers() const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBufferDirtyTiles, targets_->dirtyTiles.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBufferOpenTiles, targets_->openTiles.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBufferTileCommands, commands_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBufferTilePoints, points_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBufferTileState, state_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBufferTileStats, statsBuf_.id());
}

void GpuTileLists::dispatch(GLuint prog, int invocations) {
    bindBuffers();
    glUseProgram(prog);
    glDispatchCompute(GLuint((invocations + kGroupSize - 1) / kGroupSize), 1, 1);
}

void GpuTileLists::resetCount(int list) {
    glClearNamedBufferSubData(commands_.id(), GL_R32UI, GLintptr(list) * 4 * sizeof(std::uint32_t),
                              sizeof(std::uint32_t), GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
}

void GpuTileLists::updateOpaque(int reachTiles) {
    const GLuint opaque = stage("STAGE_OPAQUE");
    const ScreenRect& r = ctx_->rect;
    glProgramUniform4i(opaque, Uniforms{opaque}.loc("uRect"), r.x0, r.y0, r.x1, r.y1);
    Uniforms{opaque}.i2("uSize", {targets_->width(), targets_->height()});
    dispatch(opaque, tiles_);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    const GLuint erode = stage("STAGE_ERODE_ROWS");
    Uniforms{erode}.i("uReach", reachTiles);
    dispatch(erode, tiles_);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

void GpuTileLists::slabList(int first, int last, int reachTiles, int chunk) {
    resetCount(kSlab);
    const GLuint prog = stage("STAGE_SLAB");
    const Uniforms u{prog};
    u.i("uReach", reachTiles);
    u.i("uFirst", first);
    u.i("uLast", last);
    u.i("uChunkStat", tiles_ + chunk);
    dispatch(prog, tiles_);
    glMemoryBarrier(kListBarrier);
}

void GpuTileLists::generationLists(const std::vector<int>& grow, int updateGrow, glm::ivec2 applyBits, int writeBits,
                                   int generation) {
    const int lists = int(grow.size());
    for (int i = 0; i < lists; ++i) resetCount(kGen + i);
    for (int l : {kUpdate, kApply, kWrite}) resetCount(l);
    const int growMax = std::max(updateGrow, lists ? *std::max_element(grow.begin(), grow.end()) : 0);
    const GLuint rows = stage("STAGE_MARK_ROWS");
    Uniforms{rows}.i("uGrowMax", growMax);
    dispatch(rows, targets_->marksX() * targets_->marksY());
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    const GLuint prog = stage("STAGE_GEN_TILES");
    const Uniforms u{prog};
    u.i("uGrowMax", growMax);
    u.i("uLists", lists);
    u.i("uFirstList", kGen);
    if (lists) glProgramUniform1iv(prog, u.loc("uGrow"), GLsizei(lists), grow.data());
    u.i("uUpdateList", kUpdate);
    u.i("uUpdateGrow", updateGrow);
    u.i("uGenStat", tiles_ + chunks_ + generation);
    u.i2("uApplyBits", applyBits);
    u.i("uApplyList", kApply);
    u.i("uWriteBits", writeBits);
    u.i("uWriteList", kWrite);
    dispatch(prog, tiles_);
    glMemoryBarrier(kListBarrier);
}

void GpuTileLists::generationListsScaled(const std::vector<int>& reach, glm::ivec2 applyBits, int writeBits,
                                         int generation) {
    const int lists = int(reach.size());
    for (int i = 0; i < lists; ++i) resetCount(kGen + i);
    for (int l : {kUpdate, kApply, kWrite}) resetCount(l);
    const HaloFieldLayout& field = targets_->fieldLayout();
    const int reachMax = lists ? *std::max_element(reach.begin(), reach.end()) : 0;
    auto scaled = [&](GLuint prog) {
        const Uniforms u{prog};
        u.i("uGrowMax", reachMax);
        u.i("uScaleQ64", field.scaleQ64);
        u.i2("uFrameSize", {targets_->width(), targets_->height()});
        u.i2("uFieldSize", {field.width, field.height});
        u.i("uFieldTilesX", fieldTilesX_);
        u.v2("uFieldPointScale", {2.0 / fieldPaddedWidth(), 2.0 / fieldPaddedHeight()});
        u.i("uUpdateReach", lists ? reach.back() : 0);
        return u;
    };
    const GLuint rows = stage("STAGE_SCALED_ROWS");
    scaled(rows);
    dispatch(rows, targets_->marksY() * tilesX_);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    const GLuint prog = stage("STAGE_SCALED_TILES");
    const Uniforms u = scaled(prog);
    u.i("uFieldTilesY", fieldTilesY_);  // the tile stages' (the rows stage reads none)
    u.i("uLists", lists);
    u.i("uFirstList", kGen);
    if (lists) glProgramUniform1iv(prog, u.loc("uGrow"), GLsizei(lists), reach.data());
    u.i("uUpdateList", kUpdate);
    u.i("uGenStat", tiles_ + chunks_ + generation);
    u.i2("uApplyBits", applyBits);
    u.i("uApplyList", kApply);
    dispatch(prog, tiles_);
    glMemoryBarrier(kListBarrier);  // the history, for the copies' list
    const GLuint write = stage("STAGE_SCALED_WRITE");
    const Uniforms w = scaled(write);
    w.i("uFieldTilesY", fieldTilesY_);
    w.i("uWriteBits", writeBits);
    w.i("uWriteList", kWrite);
    dispatch(write, tiles_);
    glMemoryBarrier(kListBarrier);
}

void GpuTileLists::historyList(int list, glm::ivec2 bits) {
    resetCount(list);
    const GLuint prog = stage("STAGE_UNION");
    const Uniforms u{prog};
    u.i2("uApplyBits", bits);
    u.i("uApplyList", list);
    dispatch(prog, tiles_);
    glMemoryBarrier(kListBarrier);
}

void GpuTileLists::copyTiles(GLuint from, GLuint toFbo, int list, bool field) {
    const int G = targets_->groups();
    std::vector<std::string> defs = {"HALO_GROUPS " + std::to_string(G)};
    if (G > 1) defs.push_back("HALO_LAYERED");
    const GLuint prog = ctx_->shaders.program("tiles.vert", "tile_copy.frag", defs);
    // Whole tiles, as glCopyImageSubData copies the runs: not scissored to the frame's rectangle.
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, toFbo);
    glBindTextureUnit(kUnitField, from);
    glDisable(GL_SCISSOR_TEST);
    if (field) copyDraw_.useList(*this, list, fieldPaddedWidth(), fieldPaddedHeight());
    else copyDraw_.useList(*this, list);
    copyDraw_.draw(prog, ctx_->vao.id());
    glEnable(GL_SCISSOR_TEST);
    ++ctx_->passes;
}

void GpuTileLists::drawPoints(int list) const {
    glBindVertexArray(vao_.id());
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, commands_.id());
    glDrawArraysIndirect(GL_POINTS, reinterpret_cast<const void*>(std::uintptr_t(list) * 4 * sizeof(std::uint32_t)));
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);  // a caller's GL work (the studio's) expects none
}

void GpuTileLists::readStats(gl::Waits& waits) {
    stats_.resize(std::size_t(tiles_) + std::size_t(2 * chunks_ + 2));
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // the counts the stages wrote
    waits.readBuffer(statsBuf_.id(), 0, GLsizeiptr(stats_.size() * sizeof(std::uint32_t)), stats_.data());
}

} // namespace halo::pipeline
