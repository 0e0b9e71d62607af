#include "pipeline/VolumeTextures.h"

#include "pipeline/LookupTables.h"

#include "halo/Error.h"
#include "halo/FramePlan.h"
#include "halo/LabelMap.h"
#include "halo/GlBindings.h"
#include "halo/Scene.h"
#include "halo/Smoothing.h"
#include "halo/Volume.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace halo::pipeline {

namespace {

// Per-voxel central differences of `v` (the uploaded values normalised to [0, 1], smoothed when
// the plan says), in normalised value per voxel step along each index axis:
// (f(i+1) - f(i-1)) / 2 with edge voxels repeated. Trilinear
// interpolation of these equals the central difference of trilinearly interpolated values one
// voxel apart (what the shader computes without this texture). The texture has one ghost voxel
// on every side so that this also holds within half a voxel of the faces, where the shader's
// difference falls linearly to 0 at the ghost: a ghost's component along the axis it lies
// outside is 0, the others repeat the nearest voxel's.
gl::Texture makeGradientTexture(const std::vector<float>& v, glm::ivec3 d) {
    const glm::ivec3 p = d + 2;  // padded
    const std::size_t n = std::size_t(p.x) * p.y * p.z;
    std::vector<std::uint16_t> half(n * 4, 0);
    auto idx = [&](int i, int j, int k) { return std::size_t(i) + std::size_t(d.x) * (std::size_t(j) + std::size_t(d.y) * k); };
    auto toHalf = [](float f) {
        // IEEE binary16 with round-to-nearest; gradients are small, no infinities arise.
        std::uint32_t x;
        std::memcpy(&x, &f, 4);
        const std::uint32_t sign = (x >> 16) & 0x8000u;
        int e = int((x >> 23) & 0xff) - 127 + 15;
        std::uint32_t m = x & 0x7fffffu;
        if (e <= 0) {
            if (e < -10) return std::uint16_t(sign);
            m |= 0x800000u;
            const int shift = 14 - e;
            std::uint32_t r = m >> shift;
            if ((m >> (shift - 1)) & 1u) ++r;
            return std::uint16_t(sign | r);
        }
        if (e >= 31) return std::uint16_t(sign | 0x7bffu);
        std::uint32_t r = (std::uint32_t(e) << 10) | (m >> 13);
        if (m & 0x1000u) ++r;
        return std::uint16_t(sign | r);
    };
    const float s = 0.5f;
    for (int pk = 0; pk < p.z; ++pk)
        for (int pj = 0; pj < p.y; ++pj)
            for (int pi = 0; pi < p.x; ++pi) {
                const int i = std::clamp(pi - 1, 0, d.x - 1), j = std::clamp(pj - 1, 0, d.y - 1), k = std::clamp(pk - 1, 0, d.z - 1);
                const bool outX = pi == 0 || pi == p.x - 1, outY = pj == 0 || pj == p.y - 1, outZ = pk == 0 || pk == p.z - 1;
                const float gx = outX ? 0.0f : (v[idx(std::min(i + 1, d.x - 1), j, k)] - v[idx(std::max(i - 1, 0), j, k)]) * s;
                const float gy = outY ? 0.0f : (v[idx(i, std::min(j + 1, d.y - 1), k)] - v[idx(i, std::max(j - 1, 0), k)]) * s;
                const float gz = outZ ? 0.0f : (v[idx(i, j, std::min(k + 1, d.z - 1))] - v[idx(i, j, std::max(k - 1, 0))]) * s;
                std::uint16_t* o = &half[(std::size_t(pi) + std::size_t(p.x) * (std::size_t(pj) + std::size_t(p.y) * pk)) * 4];
                o[0] = toHalf(gx); o[1] = toHalf(gy); o[2] = toHalf(gz); o[3] = 0;
            }
    gl::Texture t = gl::createTexture(GL_TEXTURE_3D);
    glTextureStorage3D(t.id(), 1, GL_RGBA16F, p.x, p.y, p.z);
    if (glGetError() == GL_OUT_OF_MEMORY) throw RenderError("not enough GPU memory for the gradient texture");
    glTextureSubImage3D(t.id(), 0, 0, 0, 0, p.x, p.y, p.z, GL_RGBA, GL_HALF_FLOAT, half.data());
    gl::setLinearClamp3D(t);
    gl::checkError("uploading the gradient texture");
    return t;
}

} // namespace

void VolumeTextures::upload(std::shared_ptr<const Volume> vol, int max3D) {
    if (!vol || vol->voxelCount() == 0) throw RenderError("no volume to upload");
    const glm::ivec3 dm = vol->dims();
    if (dm.x > max3D || dm.y > max3D || dm.z > max3D)
        throw RenderError("volume " + std::to_string(dm.x) + "x" + std::to_string(dm.y) + "x" +
                          std::to_string(dm.z) + " exceeds this GPU's 3D texture limit of " +
                          std::to_string(max3D) + " per axis; load it downsampled");
    // Normalised 16-bit values: enough precision for 12-bit CT and any 8/16-bit data, half the
    // memory of float. Non-finite floats map to 0 (the range minimum), as in Volume::normalized.
    const std::size_t n = vol->voxelCount();
    std::vector<std::uint16_t> texels(n);
    const double lo = vol->minValue(), hi = vol->maxValue();
    const double scale = hi > lo ? 65535.0 / (hi - lo) : 0.0;
    auto convert = [&](auto* p) {
        for (std::size_t i = 0; i < n; ++i) {
            const double v = double(p[i]);
            texels[i] = std::isfinite(v) ? std::uint16_t(std::clamp((v - lo) * scale + 0.5, 0.0, 65535.0)) : 0;
        }
    };
    switch (vol->type()) {
    case VoxelType::UInt8: convert(reinterpret_cast<const std::uint8_t*>(vol->data())); break;
    case VoxelType::UInt16: convert(reinterpret_cast<const std::uint16_t*>(vol->data())); break;
    case VoxelType::Int16: convert(reinterpret_cast<const std::int16_t*>(vol->data())); break;
    case VoxelType::Float32: convert(reinterpret_cast<const float*>(vol->data())); break;
    }
    while (glGetError() != GL_NO_ERROR) {}
    gl::Texture t = gl::createTexture(GL_TEXTURE_3D);
    glTextureStorage3D(t.id(), 1, GL_R16, dm.x, dm.y, dm.z);
    if (glGetError() == GL_OUT_OF_MEMORY)
        throw RenderError("not enough GPU memory for a " + std::to_string(n * 2 >> 20) +
                          " MiB volume texture; load it downsampled");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage3D(t.id(), 0, 0, 0, 0, dm.x, dm.y, dm.z, GL_RED, GL_UNSIGNED_SHORT, texels.data());
    gl::setLinearClamp3D(t);
    gl::checkError("uploading the volume");
    gl::Texture colors;
    if (vol->hasColor()) {  // the volume's own colours, 8 bits a component as the files hold them
        colors = gl::createTexture(GL_TEXTURE_3D);
        glTextureStorage3D(colors.id(), 1, GL_RGB8, dm.x, dm.y, dm.z);
        if (glGetError() == GL_OUT_OF_MEMORY)
            throw RenderError("not enough GPU memory for a " + std::to_string(n * 3 >> 20) +
                              " MiB colour texture; load it downsampled");
        glTextureSubImage3D(colors.id(), 0, 0, 0, 0, dm.x, dm.y, dm.z, GL_RGB, GL_UNSIGNED_BYTE, vol->colors().data());
        gl::setLinearClamp3D(colors);
        gl::checkError("uploading the volume's colours");
    }
    values_ = std::move(t);
    colors_ = std::move(colors);
    gradients_.reset();
    if (labels_ && labels_->dims != dm) {  // a new grid: the old labels no longer fit
        labels_.reset();
        labelTex_.reset();
        solidTex_.reset();
        solidKey_.clear();
    }
    texels_ = std::move(texels);
    volume_ = std::move(vol);
    buildBricks();
    autoGradientScale_ = halo::autoGradientScale(*volume_);
}

void VolumeTextures::uploadLabels(std::shared_ptr<const LabelMap> labels) {
    solidTex_.reset();
    solidKey_.clear();
    if (!labels) {
        labels_.reset();
        labelTex_.reset();
        return;
    }
    if (!volume_ || labels->dims != volume_->dims())
        throw RenderError("the label map's grid does not match the volume's");
    const glm::ivec3 dm = labels->dims;
    while (glGetError() != GL_NO_ERROR) {}
    gl::Texture t = gl::createTexture(GL_TEXTURE_3D);
    glTextureStorage3D(t.id(), 1, GL_R16UI, dm.x, dm.y, dm.z);
    if (glGetError() == GL_OUT_OF_MEMORY) throw RenderError("not enough GPU memory for the label map");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage3D(t.id(), 0, 0, 0, 0, dm.x, dm.y, dm.z, GL_RED_INTEGER, GL_UNSIGNED_SHORT, labels->voxels.data());
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) glTextureParameteri(t.id(), w, GL_CLAMP_TO_EDGE);
    gl::checkError("uploading the label map");
    labelTex_ = std::move(t);
    labels_ = std::move(labels);
}

void VolumeTextures::bindSolidField(const FramePlan& plan) {
    if (!plan.labelSolid || !labels_) return;
    std::vector<float> key(std::size_t(plan.labelCount));
    for (int i = 0; i < plan.labelCount; ++i)
        key[std::size_t(i)] = float(plan.labelTable[std::size_t(kLabelRowShow) * plan.labelCount + i].g);
    if (!solidTex_ || key != solidKey_) {
        const std::vector<float> field = solidLabelField(*labels_, plan);
        const glm::ivec3 dm = labels_->dims;
        gl::Texture t = gl::createTexture(GL_TEXTURE_3D);
        glTextureStorage3D(t.id(), 1, GL_R32F, dm.x, dm.y, dm.z);
        if (glGetError() == GL_OUT_OF_MEMORY) throw RenderError("not enough GPU memory for the solid labels' field");
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage3D(t.id(), 0, 0, 0, 0, dm.x, dm.y, dm.z, GL_RED, GL_FLOAT, field.data());
        gl::setLinearClamp3D(t);
        gl::checkError("uploading the solid labels' field");
        solidTex_ = std::move(t);
        solidKey_ = std::move(key);
    }
    glBindTextureUnit(kUnitSolidField, solidTex_.id());
}

void VolumeTextures::buildBricks() {
    const glm::ivec3 dm = volume_->dims();
    bricks_ = (dm + kBrick - 1) / kBrick;
    const std::size_t nb = std::size_t(bricks_.x) * bricks_.y * bricks_.z;
    brickMin_.assign(nb, 65535);
    brickMax_.assign(nb, 0);
    for (int k = 0; k < dm.z; ++k)
        for (int j = 0; j < dm.y; ++j)
            for (int i = 0; i < dm.x; ++i) {
                const std::uint16_t v = texels_[std::size_t(i) + std::size_t(dm.x) * (std::size_t(j) + std::size_t(dm.y) * k)];
                // A voxel is read by samples in its own brick and, through the apron, by
                // those of the neighbouring bricks it borders.
                for (int bk = std::max(0, (k - 1) / kBrick); bk <= std::min(bricks_.z - 1, (k + 1) / kBrick); ++bk)
                    for (int bj = std::max(0, (j - 1) / kBrick); bj <= std::min(bricks_.y - 1, (j + 1) / kBrick); ++bj)
                        for (int bi = std::max(0, (i - 1) / kBrick); bi <= std::min(bricks_.x - 1, (i + 1) / kBrick); ++bi) {
                            const std::size_t b = std::size_t(bi) + std::size_t(bricks_.x) * (std::size_t(bj) + std::size_t(bricks_.y) * bk);
                            brickMin_[b] = std::min(brickMin_[b], v);
                            brickMax_[b] = std::max(brickMax_[b], v);
                        }
            }
}

void VolumeTextures::bind(bool gradients, glm::dvec3 sigma) {
    if (gradients && (!gradients_ || sigma != gradientSigma_)) {
        // The values as the shader reads them (16-bit, normalised), smoothed when asked.
        std::vector<float> f(texels_.size());
        for (std::size_t i = 0; i < f.size(); ++i) f[i] = float(texels_[i]) / 65535.0f;
        gaussianSmooth(f, volume_->dims(), sigma);
        gradients_ = makeGradientTexture(f, volume_->dims());
        gradientSigma_ = sigma;
    }
    glBindTextureUnit(kUnitVolume, values_.id());
    if (gradients_) glBindTextureUnit(kUnitGradient, gradients_.id());
    if (labelTex_) glBindTextureUnit(kUnitLabels, labelTex_.id());
    if (colors_) glBindTextureUnit(kUnitColorVolume, colors_.id());
}

void VolumeTextures::cubicBrickRanges(std::vector<std::uint16_t>& lo, std::vector<std::uint16_t>& hi) const {
    // Catmull-Rom reads two slices beyond the cell (the apron is one voxel) and overshoots the
    // range of its four slices by at most the sum of its negative weights, 2 x 2/27 < 0.15 of
    // the range: each brick's range becomes its neighbours' and its own, widened by 0.15 of it.
    auto at = [&](int i, int j, int k) { return std::size_t(i) + std::size_t(bricks_.x) * (std::size_t(j) + std::size_t(bricks_.y) * k); };
    for (int bk = 0; bk < bricks_.z; ++bk)
        for (int bj = 0; bj < bricks_.y; ++bj)
            for (int bi = 0; bi < bricks_.x; ++bi) {
                int a = 65535, b = 0;
                for (int k = std::max(0, bk - 1); k <= std::min(bricks_.z - 1, bk + 1); ++k)
                    for (int j = std::max(0, bj - 1); j <= std::min(bricks_.y - 1, bj + 1); ++j)
                        for (int i = std::max(0, bi - 1); i <= std::min(bricks_.x - 1, bi + 1); ++i) {
                            a = std::min(a, int(brickMin_[at(i, j, k)]));
                            b = std::max(b, int(brickMax_[at(i, j, k)]));
                        }
                if (a > b) continue;  // no voxel (cannot happen: every brick holds one)
                const int m = int(std::ceil(0.15 * (b - a)));
                lo[at(bi, bj, bk)] = std::uint16_t(std::max(0, a - m));
                hi[at(bi, bj, bk)] = std::uint16_t(std::min(65535, b + m));
            }
}

BrickOccupancy VolumeTextures::occupancy(const LookupTables& luts, const FramePlan& plan) const {
    BrickOccupancy occ;
    occ.bricks = bricks_;
    occ.size = glm::dvec3(kBrick) / glm::dvec3(volume_->dims());
    occ.used.assign(brickMin_.size(), 0);
    if (plan.labelSolid) {  // a solid label is opaque whatever the transfer function says
        std::fill(occ.used.begin(), occ.used.end(), std::uint8_t(1));
        return occ;
    }
    // Prefix counts of the non-zero entries of each table: a brick's test is O(1).
    auto prefix = [](int lutSize, auto&& entry) {
        std::vector<int> c(std::size_t(lutSize) + 1, 0);
        for (int i = 0; i < lutSize; ++i) c[i + 1] = c[i] + (entry(i) > 0.0f ? 1 : 0);
        return c;
    };
    const std::vector<float>& tf = luts.transferFunction();
    const std::vector<int> tfCount = prefix(kTfSize, [&](int i) { return tf[std::size_t(i) * 4 + 3]; });
    std::vector<int> hvCount[kMaxHalos];
    const std::vector<float>& hv = luts.valueInfluence();
    for (int j = 0; j < kMaxHalos; ++j)
        if (plan.halos[j].active && !plan.halos[j].linked)
            hvCount[j] = prefix(kHvSize, [&](int i) { return hv[LookupTables::valueInfluenceIndex(i, j)]; });
    // Lookup tables are checked one entry beyond each range, as GL_LINEAR reads the neighbouring
    // entry.
    auto occupied = [](int lutSize, const std::vector<int>& count, std::uint16_t lo, std::uint16_t hi) {
        const int a = std::max(0, int(std::floor(lo / 65535.0 * (lutSize - 1))) - 1);
        const int b = std::min(lutSize - 1, int(std::ceil(hi / 65535.0 * (lutSize - 1))) + 1);
        return count[b + 1] - count[a] > 0;
    };
    std::vector<std::uint16_t> lo = brickMin_, hi = brickMax_;
    if (plan.cubicAxis >= 0) cubicBrickRanges(lo, hi);
    for (std::size_t b = 0; b < occ.used.size(); ++b) {
        bool used = occupied(kTfSize, tfCount, lo[b], hi[b]);
        for (int j = 0; j < kMaxHalos && !used; ++j)
            if (!hvCount[j].empty()) used = occupied(kHvSize, hvCount[j], lo[b], hi[b]);
        occ.used[b] = used ? 1 : 0;
    }
    return occ;
}

bool VolumeTextures::occupiedBox(const BrickOccupancy& occ, glm::dvec3& boxLo, glm::dvec3& boxHi) const {
    glm::ivec3 bLo(INT32_MAX), bHi(-1);
    for (int bk = 0; bk < occ.bricks.z; ++bk)
        for (int bj = 0; bj < occ.bricks.y; ++bj)
            for (int bi = 0; bi < occ.bricks.x; ++bi) {
                if (!occ.at({bi, bj, bk})) continue;
                bLo = glm::min(bLo, glm::ivec3(bi, bj, bk));
                bHi = glm::max(bHi, glm::ivec3(bi, bj, bk));
            }
    if (bHi.x < 0) return false;
    // Voxels bLo*8 .. bHi*8+7 (the apron is inside the brick ranges): samples beyond half a
    // voxel outside them read nothing else.
    const glm::dvec3 dm(volume_->dims());
    boxLo = glm::clamp((glm::dvec3(bLo * kBrick) - 0.5) / dm, 0.0, 1.0);
    boxHi = glm::clamp((glm::dvec3(bHi * kBrick + kBrick) + 0.5) / dm, 0.0, 1.0);
    return true;
}

} // namespace halo::pipeline
