#include "pipeline/FrameTargets.h"

#include "halo/GlBindings.h"
#include "pipeline/VolumeTextures.h"
#include "Parallel.h"

#include <algorithm>
#include <limits>

namespace halo::pipeline {

namespace {
// A halo image of `groups` layers: an array texture, or for one group a plain 2D texture of
// `components` channels (a fetch returns 0 for the missing ones but 1 for a missing alpha, which
// the shaders mask with the active channels like any unused channel).
gl::Texture haloImage(int w, int h, int groups, int components, bool linear = false) {
    if (groups > 1) return gl::createTexture2DArray(w, h, groups, GL_RGBA32F, linear);
    return gl::createTexture2D(w, h, components == 1 ? GL_R32F : components == 2 ? GL_RG32F : GL_RGBA32F, linear);
}
// Its layers as colour attachments (the texture itself for one group).
void attachHalo(std::vector<gl::Attachment>& to, const gl::Texture& t, int groups) {
    if (groups > 1) gl::appendLayers(to, t.id(), groups);
    else to.emplace_back(t.id());
}
// A slab pass's framebuffer: the colour, the seed image's layers, and `extra` (0: none).
gl::Framebuffer slabFramebuffer(const gl::Texture& color, const gl::Texture& seeds, int groups, GLuint extra) {
    std::vector<gl::Attachment> a = {color.id()};
    attachHalo(a, seeds, groups);
    if (extra) a.emplace_back(extra);
    return gl::createFramebuffer(a);
}
// The parameter s in [0, sMax] at which the ray q0 + s qd (brick units: brick b spans [b, b + 1]
// on each axis) first enters a used brick of `occ`; -1 if it enters none. A 3D DDA over the
// bricks from the one holding q0.
double firstUsedBrick(const BrickOccupancy& occ, glm::dvec3 q0, glm::dvec3 qd, double sMax) {
    glm::ivec3 cell = glm::clamp(glm::ivec3(glm::floor(q0)), glm::ivec3(0), occ.bricks - 1);
    glm::ivec3 step(0);
    glm::dvec3 next(std::numeric_limits<double>::infinity()), delta = next;
    for (int a = 0; a < 3; ++a) {
        if (qd[a] > 0) {
            step[a] = 1;
            next[a] = (cell[a] + 1 - q0[a]) / qd[a];
            delta[a] = 1.0 / qd[a];
        } else if (qd[a] < 0) {
            step[a] = -1;
            next[a] = (cell[a] - q0[a]) / qd[a];
            delta[a] = -1.0 / qd[a];
        }
    }
    double s = 0;
    for (;;) {
        if (occ.at(cell)) return s;
        const int a = next.x <= next.y ? (next.x <= next.z ? 0 : 2) : (next.y <= next.z ? 1 : 2);
        s = std::max(s, next[a]);
        if (!(s <= sMax)) return -1;
        cell[a] += step[a];
        if (cell[a] < 0 || cell[a] >= occ.bricks[a]) return -1;
        next[a] += delta[a];
    }
}

// [t0, t1] of the ray o + t d (texture coordinates) narrowed to the span from where it enters
// its first used brick to where it leaves its last; false if it meets none.
bool narrowToBricks(const BrickOccupancy& occ, glm::dvec3 o, glm::dvec3 d, double& t0, double& t1) {
    const glm::dvec3 qd = d / occ.size;
    const double s0 = firstUsedBrick(occ, (o + t0 * d) / occ.size, qd, t1 - t0);
    if (s0 < 0) return false;
    const double s1 = firstUsedBrick(occ, (o + t1 * d) / occ.size, -qd, t1 - t0 - s0);
    t0 += s0;
    t1 -= std::max(0.0, s1);
    return t0 <= t1;
}
} // namespace

void FrameTargets::ensure(int width, int height, int groups, int components) {
    if (groups > 1) components = 4;
    if (width == w_ && height == h_ && groups == groups_ && components == components_) return;
    w_ = width;
    h_ = height;
    groups_ = groups;
    components_ = components;
    const int G = groups_, C = components_;
    for (int k = 0; k < 2; ++k) {
        color[k] = gl::createTexture2D(w_, h_);
        acc[k] = haloImage(w_, h_, G, C);
    }
    seed = haloImage(w_, h_, G, C);
    seedChunk = haloImage(w_, h_, G, C);
    std::vector<gl::Attachment> m;
    attachHalo(m, seed, G);
    mergeFbo = gl::createFramebuffer(m);
    out = gl::createTexture2D(w_, h_);
    for (int k = 0; k < 2; ++k) {
        slabFbo[k] = slabFramebuffer(color[k], seedChunk, G, 0);
        slabMergeFbo[k] = slabFramebuffer(color[k], seed, G, 0);
        for (int c = 0; c < 2; ++c) {
            std::vector<gl::Attachment> u;
            attachHalo(u, acc[k], G);
            u.emplace_back(color[c].id());
            updateFbo[k][c] = gl::createFramebuffer(u);
        }
        std::vector<gl::Attachment> a2;
        attachHalo(a2, acc[k], G);
        accFbo[k] = gl::createFramebuffer(a2);
        colorFbo[k] = gl::createFramebuffer({color[k].id()});
    }
    prevPoint.reset();
    sliceRange = gl::createTexture2D(w_, h_, GL_RG32I);
    tilesX = (w_ + kGenerationTile - 1) / kGenerationTile;
    tilesY = (h_ + kGenerationTile - 1) / kGenerationTile;
    GLuint buf = 0;
    glCreateBuffers(1, &buf);
    dirtyTiles = gl::Buffer(buf);
    glNamedBufferData(buf, GLsizeiptr(sizeof(std::uint32_t)) * marksX() * marksY(), nullptr, GL_DYNAMIC_READ);
    glCreateBuffers(1, &buf);
    openTiles = gl::Buffer(buf);
    glNamedBufferData(buf, GLsizeiptr(sizeof(std::uint32_t)) * tilesX * tilesY, nullptr, GL_DYNAMIC_READ);
    rangeKey_.clear();
    outFbo = gl::createFramebuffer({out.id()});
    fw_ = fh_ = 0;
    gl::checkError("allocating frame targets");
}

void FrameTargets::ensurePrevPoint() {
    if (prevPoint) return;
    prevPoint = gl::createTexture2D(w_, h_);
    for (int k = 0; k < 2; ++k) {
        slabPrevFbo[k] = slabFramebuffer(color[k], seedChunk, groups_, prevPoint.id());
        slabMergePrevFbo[k] = slabFramebuffer(color[k], seed, groups_, prevPoint.id());
    }
    gl::checkError("allocating the previous-point image");
}

// Halo field targets at 1/scale of the frame (bilinear when read at the frame's size).
void FrameTargets::ensureField(const HaloFieldLayout& layout) {
    const bool same = layout.width == fw_ && layout.height == fh_ && layout.scaleQ64 == field_.scaleQ64 &&
                      int(spread.size()) == std::max(1, layout.passes) && fieldGroups_ == groups_ &&
                      fieldComponents_ == components_;
    field_ = layout;
    if (same) return;
    fw_ = layout.width;
    fh_ = layout.height;
    fieldGroups_ = groups_;
    fieldComponents_ = components_;
    const int G = groups_, C = components_;
    h0 = haloImage(fw_, fh_, G, C, true);
    spread.clear();
    spreadFbo.clear();
    for (int k = 0; k < std::max(1, layout.passes); ++k) {
        spread.push_back(haloImage(fw_, fh_, G, C, true));
        std::vector<gl::Attachment> a;
        attachHalo(a, spread.back(), G);
        spreadFbo.push_back(gl::createFramebuffer(a));
    }
    // The update's mask, written by the gradient pass: a reduced field's S at the field's size,
    // read bilinearly like the field; at the frame's size S filtered (halo_gradient.frag).
    seedReduced = haloImage(fw_, fh_, G, C, true);
    std::vector<gl::Attachment> g;
    attachHalo(g, h0, G);
    attachHalo(g, seedReduced, G);
    gradFbo = gl::createFramebuffer(g);
    pending.clear();
    pendingFbo.clear();
    pendingW_ = pendingH_ = 0;
    gl::checkError("allocating halo field targets");
}

void FrameTargets::ensureDepthWindow(int lag) {
    if (int(pending.size()) >= lag && pendingW_ == w_ && pendingH_ == h_) return;
    if (pendingW_ != w_ || pendingH_ != h_) pending.clear(), pendingFbo.clear();
    while (int(pending.size()) < lag) {
        pending.push_back(haloImage(fw_, fh_, groups_, components_, true));
        std::vector<gl::Attachment> a;
        attachHalo(a, pending.back(), groups_);
        pendingFbo.push_back(gl::createFramebuffer(a));
    }
    pendingW_ = w_;
    pendingH_ = h_;
}

void FrameTargets::clearForFrame(bool halos) {
    auto clear = [](const gl::Texture& t) { glClearTexImage(t.id(), 0, GL_RGBA, GL_FLOAT, nullptr); };
    ci = 0;
    ai = 0;
    clear(color[0]);
    clear(color[1]);
    clear(seed);
    clear(seedChunk);
    if (halos) {
        clear(acc[0]);
        clear(acc[1]);
        clear(h0);
        if (seedReduced) clear(seedReduced);  // a limited gradient pass writes only its tiles
        for (const gl::Texture& t : spread) clear(t);
        for (const gl::Texture& t : pending) clear(t);  // a limited generation copies only its tiles
        glClearNamedBufferData(dirtyTiles.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
        glClearNamedBufferData(openTiles.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    }
    lastField = h0 ? h0.id() : 0;
}

void FrameTargets::updateSliceRanges(const FrameSetup& fs, const BrickOccupancy* occ) {
    std::vector<double> key = {double(w_), double(h_), double(fs.fullWidth), double(fs.fullHeight),
                               double(fs.offsetX), double(fs.offsetY), fs.dmin, fs.step, double(fs.sliceCount),
                               fs.tanHalfFovY, fs.orthoHalfHeight, fs.perspective ? 1.0 : 0.0,
                               fs.clipLo.x, fs.clipLo.y, fs.clipLo.z, fs.clipHi.x, fs.clipHi.y, fs.clipHi.z};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) key.push_back(fs.eyeToTex[c][r]);
    for (const glm::dvec4& pl : fs.planesEye)
        for (int c = 0; c < 4; ++c) key.push_back(pl[c]);
    const std::vector<std::uint8_t> noBricks;
    const std::vector<std::uint8_t>& bricks = occ ? occ->used : noBricks;
    if (key == rangeKey_ && bricks == rangeBricks_) return;
    raySamples_ = 0;
    const glm::dmat3 toTex(fs.eyeToTex);
    rangeData_.assign(std::size_t(w_) * h_ * 2, 0);
    tileFirst.assign(std::size_t(tilesX) * tilesY, std::numeric_limits<std::int32_t>::max());
    tileLast.assign(tileFirst.size(), std::numeric_limits<std::int32_t>::min());
    // Rows over the cores (the brick walk is about 10 ms at 512^2 on one), then the tiles.
    parallelFor(h_, workerCount(), [&](int y) {
        for (int x = 0; x < w_; ++x) {
            glm::dvec3 o, dir;
            fs.ray(x, y, o, dir);
            int k0 = 1, k1 = 0;
            double t0 = 0, t1 = 0;
            if (!fs.rayInterval(o, dir, t0, t1) ||
                (occ && !narrowToBricks(*occ, glm::dvec3(fs.eyeToTex * glm::dvec4(o, 1.0)), toTex * dir, t0, t1)) ||
                !fs.slicesOf(o, dir, t0, t1, k0, k1)) {
                k0 = 1;
                k1 = 0;
            }
            rangeData_[(std::size_t(y) * w_ + x) * 2] = k0;
            rangeData_[(std::size_t(y) * w_ + x) * 2 + 1] = k1;
        }
    });
    for (int y = 0; y < h_; ++y)
        for (int x = 0; x < w_; ++x) {
            const int k0 = rangeData_[(std::size_t(y) * w_ + x) * 2], k1 = rangeData_[(std::size_t(y) * w_ + x) * 2 + 1];
            if (k0 > k1) continue;
            raySamples_ += k1 - k0 + 1;
            const std::size_t tile = std::size_t(y / kGenerationTile) * tilesX + x / kGenerationTile;
            tileFirst[tile] = std::min(tileFirst[tile], k0);
            tileLast[tile] = std::max(tileLast[tile], k1);
        }
    glTextureSubImage2D(sliceRange.id(), 0, 0, 0, w_, h_, GL_RG_INTEGER, GL_INT, rangeData_.data());
    rangeKey_ = std::move(key);
    rangeBricks_ = bricks;
}

} // namespace halo::pipeline
