#include "pipeline/VolumeTextures.h"

#include "pipeline/LookupTables.h"

#include "halo/Error.h"
#include "halo/FramePlan.h"
#include "halo/LabelMap.h"
#include "halo/GlBindings.h"
#include "halo/Scene.h"
#include "halo/Smoothing.h"
#include "halo/Volume.h"

#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace halo::pipeline {

namespace {

std::string dimsText(glm::ivec3 d) { return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z); }

// IEEE binary16 with round-to-nearest; gradients are small, no infinities arise.
std::uint16_t toHalf(float f) {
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
}

// A box of voxels: lo .. lo + size - 1.
struct Box {
    glm::ivec3 lo{0}, size{0};
    std::size_t count() const { return std::size_t(size.x) * size.y * size.z; }
};

// The box of brick b of `part` in a volume of `d`, grown by `grow` voxels at both ends along the
// axis (clamped to the volume).
Box brickBox(const VolumePartition& part, glm::ivec3 d, int b, int grow = 0) {
    Box box{glm::ivec3(0), d};
    const int a = part.axis;
    const int lo = std::max(0, part.start[std::size_t(b)] - grow);
    const int hi = std::min(d[a] - 1, part.start[std::size_t(b)] + part.size[std::size_t(b)] - 1 + grow);
    box.lo[a] = lo;
    box.size[a] = hi - lo + 1;
    return box;
}

// The normalised 16-bit values of `box` of the volume (what the value texture holds): enough
// precision for 12-bit CT and any 8/16-bit data, half the memory of float. Non-finite floats map
// to 0 (the range minimum), as in Volume::normalized. Converted box by box, so the whole volume
// is never held twice.
std::vector<std::uint16_t> texelsOf(const Volume& vol, const Box& box) {
    std::vector<std::uint16_t> out(box.count());
    const glm::ivec3 d = vol.dims();
    const double lo = vol.minValue(), hi = vol.maxValue();
    const double scale = hi > lo ? 65535.0 / (hi - lo) : 0.0;
    auto convert = [&](auto* p) {
        std::size_t o = 0;
        for (int k = box.lo.z; k < box.lo.z + box.size.z; ++k)
            for (int j = box.lo.y; j < box.lo.y + box.size.y; ++j) {
                const auto* row = p + std::size_t(box.lo.x) + std::size_t(d.x) * (std::size_t(j) + std::size_t(d.y) * k);
                for (int i = 0; i < box.size.x; ++i) {
                    const double v = double(row[i]);
                    out[o++] = std::isfinite(v) ? std::uint16_t(std::clamp((v - lo) * scale + 0.5, 0.0, 65535.0)) : 0;
                }
            }
    };
    switch (vol.type()) {
    case VoxelType::UInt8: convert(reinterpret_cast<const std::uint8_t*>(vol.data())); break;
    case VoxelType::UInt16: convert(reinterpret_cast<const std::uint16_t*>(vol.data())); break;
    case VoxelType::Int16: convert(reinterpret_cast<const std::int16_t*>(vol.data())); break;
    case VoxelType::Float32: convert(reinterpret_cast<const float*>(vol.data())); break;
    }
    return out;
}

// A 3D texture of `size` in `format` (trilinear or nearest, clamped); throws RenderError naming
// `what` when GPU memory runs out.
gl::Texture makeTexture(GLenum format, glm::ivec3 size, bool linear, const std::string& what) {
    gl::Texture t = gl::createTexture(GL_TEXTURE_3D);
    glTextureStorage3D(t.id(), 1, format, size.x, size.y, size.z);
    if (glGetError() == GL_OUT_OF_MEMORY)
        throw RenderError("not enough GPU memory for " + what + " (" + dimsText(size) + "); load it downsampled");
    if (linear) {
        gl::setLinearClamp3D(t);
    } else {
        glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) glTextureParameteri(t.id(), w, GL_CLAMP_TO_EDGE);
    }
    return t;
}

// Uploads `box` of `data` (a whole grid of `d`, i fastest) into `t` through the unpack skips, so
// no copy of the box is made.
void uploadBox(const gl::Texture& t, GLenum format, GLenum type, const void* data, glm::ivec3 d, const Box& box) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, d.x);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, d.y);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, box.lo.x);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, box.lo.y);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, box.lo.z);
    glTextureSubImage3D(t.id(), 0, 0, 0, 0, box.size.x, box.size.y, box.size.z, format, type, data);
    for (GLenum p : {GL_UNPACK_ROW_LENGTH, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_IMAGES})
        glPixelStorei(p, 0);
}

// Brick b of the gradient texture: per-voxel central differences of the values normalised to
// [0, 1] (smoothed with `sigma` when set), in normalised value per voxel step along each index
// axis: (f(i+1) - f(i-1)) / 2 with edge voxels repeated. Trilinear interpolation of these equals
// the central difference of trilinearly interpolated values one voxel apart (what the shader
// computes without this texture). The whole texture has one ghost voxel on every side so that
// this also holds within half a voxel of the faces, where the shader's difference falls linearly
// to 0 at the ghost: a ghost's component along the axis it lies outside is 0, the others repeat
// the nearest voxel's. A brick holds the padded slices start .. start + size + 1 along the axis
// and is made from the values of its voxels and 2 + the smoothing radius beyond (so its texels
// are the whole texture's, bit for bit).
gl::Texture makeGradientBrick(const Volume& vol, const VolumePartition& part, int b, glm::dvec3 sigma) {
    const glm::ivec3 d = vol.dims();
    const int a = part.axis;
    const Box src = brickBox(part, d, b, 2 + gaussianRadius(sigma[a]));
    std::vector<float> v;
    {
        const std::vector<std::uint16_t> texels = texelsOf(vol, src);
        v.resize(texels.size());
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(texels[i]) / 65535.0f;
    }
    if (gaussianRadius(sigma.x) + gaussianRadius(sigma.y) + gaussianRadius(sigma.z) > 0) gaussianSmooth(v, src.size, sigma);
    glm::ivec3 p = d + 2, p0(0);  // the brick's padded box
    p[a] = part.size[std::size_t(b)] + 2;
    p0[a] = part.start[std::size_t(b)];
    gl::Texture t = makeTexture(GL_RGBA16F, p, true, "the gradient texture");
    // Made and uploaded in slabs of about 16 MiB along z, not held whole.
    const int slab = std::max(1, int((std::size_t(16) << 20) / (std::size_t(p.x) * p.y * 8)));
    std::vector<std::uint16_t> half(std::size_t(p.x) * p.y * std::size_t(std::min(slab, p.z)) * 4, 0);
    auto idx = [&](int i, int j, int k) {
        const glm::ivec3 q = glm::ivec3(i, j, k) - src.lo;
        return std::size_t(q.x) + std::size_t(src.size.x) * (std::size_t(q.y) + std::size_t(src.size.y) * q.z);
    };
    const float s = 0.5f;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    auto fill = [&](int bk0, int bk1, int bj0, int bj1) {
        for (int bk = bk0; bk < bk1; ++bk)
            for (int bj = bj0; bj < bj1; ++bj)
                for (int bi = 0; bi < p.x; ++bi) {
                    const int pi = bi + p0.x, pj = bj + p0.y, pk = bk + p0.z;  // in the whole padded texture
                    const int i = std::clamp(pi - 1, 0, d.x - 1), j = std::clamp(pj - 1, 0, d.y - 1), k = std::clamp(pk - 1, 0, d.z - 1);
                    const bool outX = pi == 0 || pi == d.x + 1, outY = pj == 0 || pj == d.y + 1, outZ = pk == 0 || pk == d.z + 1;
                    const float gx = outX ? 0.0f : (v[idx(std::min(i + 1, d.x - 1), j, k)] - v[idx(std::max(i - 1, 0), j, k)]) * s;
                    const float gy = outY ? 0.0f : (v[idx(i, std::min(j + 1, d.y - 1), k)] - v[idx(i, std::max(j - 1, 0), k)]) * s;
                    const float gz = outZ ? 0.0f : (v[idx(i, j, std::min(k + 1, d.z - 1))] - v[idx(i, j, std::max(k - 1, 0))]) * s;
                    std::uint16_t* o = &half[(std::size_t(bi) + std::size_t(p.x) * (std::size_t(bj) + std::size_t(p.y) * (bk - bk0))) * 4];
                    o[0] = toHalf(gx); o[1] = toHalf(gy); o[2] = toHalf(gz); o[3] = 0;
                }
    };
    for (int bk0 = 0; bk0 < p.z; bk0 += slab) {
        const int bk1 = std::min(p.z, bk0 + slab);
        parallelRanges(std::size_t(p.y), workerCount(), [&](std::size_t j0, std::size_t j1) { fill(bk0, bk1, int(j0), int(j1)); });
        glTextureSubImage3D(t.id(), 0, 0, 0, bk0, p.x, p.y, bk1 - bk0, GL_RGBA, GL_HALF_FLOAT, half.data());
    }
    gl::checkError("uploading the gradient texture");
    return t;
}

} // namespace

VolumePartition partitionVolume(glm::ivec3 d, const TextureLimits& lim) {
    // The gradients (RGBA16F, one ghost voxel a side) are the largest texture a volume gets.
    auto bytes = [](glm::ivec3 s) { return std::size_t(s.x + 2) * std::size_t(s.y + 2) * std::size_t(s.z + 2) * 8; };
    auto fits = [&](glm::ivec3 s) { return s.x + 2 <= lim.maxSize && s.y + 2 <= lim.maxSize && s.z + 2 <= lim.maxSize && bytes(s) <= lim.budgetBytes; };
    VolumePartition part;
    int over = 0, axis = d.x > d.y && d.x > d.z ? 0 : d.y > d.z ? 1 : 2;  // the longest, z on ties
    for (int a = 0; a < 3; ++a)
        if (d[a] + 2 > lim.maxSize) ++over, axis = a;
    part.axis = axis;
    const int n = d[axis];
    const std::string why = " (" + std::to_string(lim.maxSize) + " texels per axis, " +
                            std::to_string(lim.budgetBytes >> 20) + " MiB per texture)";
    if (over > 1) throw RenderError("volume " + dimsText(d) + " exceeds the 3D texture limit on two axes" + why + "; load it downsampled");
    for (int count = 1; count <= std::max(1, n - 1); ++count) {
        // Bricks of `slices` voxels, neighbours sharing one: count * (slices - 1) + 1 >= n.
        const int slices = count == 1 ? n : (n - 1 + count - 1) / count + 1;
        glm::ivec3 s = d;
        s[axis] = slices;
        if (!fits(s)) continue;
        if (count > kMaxVolumeBricks)
            throw RenderError("volume " + dimsText(d) + " needs " + std::to_string(count) + " textures" + why +
                              ", more than " + std::to_string(kMaxVolumeBricks) + "; load it downsampled");
        for (int b = 0; b * (slices - 1) < n - 1 || b == 0; ++b) {
            part.start.push_back(b * (slices - 1));
            part.size.push_back(std::min(slices, n - b * (slices - 1)));
        }
        part.count = int(part.start.size());
        return part;
    }
    throw RenderError("volume " + dimsText(d) + " does not fit the textures" + why + " even split; load it downsampled");
}

void VolumeTextures::upload(std::shared_ptr<const Volume> vol, const TextureLimits& limits) {
    if (!vol || vol->voxelCount() == 0) throw RenderError("no volume to upload");
    const glm::ivec3 dm = vol->dims();
    VolumePartition part = partitionVolume(dm, limits);
    while (glGetError() != GL_NO_ERROR) {}
    std::vector<gl::Texture> values, colors;
    for (int b = 0; b < part.count; ++b) {
        if (progress) progress("uploading", 0.5 * b / part.count);
        const Box box = brickBox(part, dm, b);
        gl::Texture t = makeTexture(GL_R16, box.size, true, "the volume texture");
        const std::vector<std::uint16_t> texels = texelsOf(*vol, box);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage3D(t.id(), 0, 0, 0, 0, box.size.x, box.size.y, box.size.z, GL_RED, GL_UNSIGNED_SHORT, texels.data());
        gl::checkError("uploading the volume");
        values.push_back(std::move(t));
        if (vol->hasColor()) {  // the volume's own colours, 8 bits a component as the files hold them
            gl::Texture c = makeTexture(GL_RGB8, box.size, true, "the colour texture");
            uploadBox(c, GL_RGB, GL_UNSIGNED_BYTE, vol->colors().data(), dm, box);
            gl::checkError("uploading the volume's colours");
            colors.push_back(std::move(c));
        }
    }
    values_ = std::move(values);
    colors_ = std::move(colors);
    gradients_.clear();
    const bool sameGrid = volume_ && volume_->dims() == dm && partition_.start == part.start && partition_.axis == part.axis;
    if (labels_ && !sameGrid) {  // a new grid: the old labels no longer fit
        labels_.reset();
        labelTex_.clear();
        solidTex_.clear();
        solidKey_.clear();
    }
    partition_ = std::move(part);
    volume_ = std::move(vol);
    buildBricks();
    if (progress) progress("uploading", 1.0);
    autoGradientScale_ = halo::autoGradientScale(*volume_);
}

std::size_t VolumeTextures::textureBytes() const {
    if (!volume_) return 0;
    const glm::ivec3 d = volume_->dims();
    std::size_t n = 0;
    for (int b = 0; b < partition_.count; ++b) {
        const std::size_t voxels = brickBox(partition_, d, b).count();
        glm::ivec3 p = d + 2;
        p[partition_.axis] = partition_.size[std::size_t(b)] + 2;
        n += voxels * (2 + (colors_.empty() ? 0 : 3) + (labelTex_.empty() ? 0 : 2) + (solidTex_.empty() ? 0 : 4));
        if (!gradients_.empty()) n += std::size_t(p.x) * p.y * p.z * 8;
    }
    return n;
}

void VolumeTextures::uploadLabels(std::shared_ptr<const LabelMap> labels) {
    solidTex_.clear();
    solidKey_.clear();
    if (!labels) {
        labels_.reset();
        labelTex_.clear();
        return;
    }
    if (!volume_ || labels->dims != volume_->dims())
        throw RenderError("the label map's grid does not match the volume's");
    const glm::ivec3 dm = labels->dims;
    while (glGetError() != GL_NO_ERROR) {}
    std::vector<gl::Texture> tex;
    for (int b = 0; b < partition_.count; ++b) {
        const Box box = brickBox(partition_, dm, b);
        gl::Texture t = makeTexture(GL_R16UI, box.size, false, "the label map");
        uploadBox(t, GL_RED_INTEGER, GL_UNSIGNED_SHORT, labels->voxels.data(), dm, box);
        gl::checkError("uploading the label map");
        tex.push_back(std::move(t));
    }
    labelTex_ = std::move(tex);
    labels_ = std::move(labels);
}

void VolumeTextures::bindSolidField(const FramePlan& plan) {
    if (!plan.labelSolid || !labels_) return;
    std::vector<float> key(std::size_t(plan.labelCount));
    for (int i = 0; i < plan.labelCount; ++i)
        key[std::size_t(i)] = float(plan.labelTable[std::size_t(kLabelRowShow) * plan.labelCount + i].g);
    if (solidTex_.empty() || key != solidKey_) {
        const std::vector<float> field = solidLabelField(*labels_, plan);
        const glm::ivec3 dm = labels_->dims;
        std::vector<gl::Texture> tex;
        for (int b = 0; b < partition_.count; ++b) {
            const Box box = brickBox(partition_, dm, b);
            gl::Texture t = makeTexture(GL_R32F, box.size, true, "the solid labels' field");
            uploadBox(t, GL_RED, GL_FLOAT, field.data(), dm, box);
            gl::checkError("uploading the solid labels' field");
            tex.push_back(std::move(t));
        }
        solidTex_ = std::move(tex);
        solidKey_ = std::move(key);
    }
    glBindTextureUnit(kUnitSolidField, solidTex_[0].id());
    const int unit = brickUnits(plan).solid;
    for (int b = 1; b < partition_.count && unit >= 0; ++b) glBindTextureUnit(GLuint(unit + b - 1), solidTex_[std::size_t(b)].id());
}

void VolumeTextures::buildBricks() {
    const glm::ivec3 dm = volume_->dims();
    bricks_ = (dm + kBrick - 1) / kBrick;
    const std::size_t nb = std::size_t(bricks_.x) * bricks_.y * bricks_.z;
    brickMin_.assign(nb, 65535);
    brickMax_.assign(nb, 0);
    // Brick b spans voxels 8b .. 8b + 7 along each axis and, with the apron, 8b - 1 .. 8b + 8
    // (what trilinear samples inside it can read). A layer of bricks at a time: its slices
    // converted as the texture holds them (not the whole volume twice), its rows of bricks
    // spread over the worker threads.
    auto span = [&](int b, int n) { return glm::ivec2(std::max(0, b * kBrick - 1), std::min(n - 1, b * kBrick + kBrick)); };
    for (int bk = 0; bk < bricks_.z; ++bk) {
        if (progress && bk % 16 == 0) progress("uploading", 0.5 + 0.5 * bk / bricks_.z);
        const glm::ivec2 z = span(bk, dm.z);
        const Box box{{0, 0, z.x}, {dm.x, dm.y, z.y - z.x + 1}};
        const std::vector<std::uint16_t> texels = texelsOf(*volume_, box);
        parallelRanges(std::size_t(bricks_.y), workerCount(), [&](std::size_t j0, std::size_t j1) {
            for (int bj = int(j0); bj < int(j1); ++bj) {
                const glm::ivec2 y = span(bj, dm.y);
                for (int bi = 0; bi < bricks_.x; ++bi) {
                    const glm::ivec2 x = span(bi, dm.x);
                    std::uint16_t lo = 65535, hi = 0;
                    for (int k = 0; k < box.size.z; ++k)
                        for (int j = y.x; j <= y.y; ++j) {
                            const std::uint16_t* row = &texels[std::size_t(dm.x) * (std::size_t(j) + std::size_t(dm.y) * k)];
                            for (int i = x.x; i <= x.y; ++i) {
                                lo = std::min(lo, row[i]);
                                hi = std::max(hi, row[i]);
                            }
                        }
                    const std::size_t b = std::size_t(bi) + std::size_t(bricks_.x) * (std::size_t(bj) + std::size_t(bricks_.y) * bk);
                    brickMin_[b] = lo;
                    brickMax_[b] = hi;
                }
            }
        });
    }
}

void VolumeTextures::makeGradients(glm::dvec3 sigma) {
    gradients_.clear();  // the old bricks' memory first
    std::vector<gl::Texture> tex;
    for (int b = 0; b < partition_.count; ++b) {
        if (progress) progress("gradients", double(b) / partition_.count);
        tex.push_back(makeGradientBrick(*volume_, partition_, b, sigma));
    }
    if (progress) progress("gradients", 1.0);
    gradients_ = std::move(tex);
    gradientSigma_ = sigma;
}

BrickUnits VolumeTextures::brickUnits(const FramePlan& plan) const {
    BrickUnits u;
    u.end = kUnitFirstBrick;
    if (partition_.count < 2) return u;
    const int extra = partition_.count - 1;
    auto take = [&](bool used, int& unit) {
        if (!used) return;
        unit = u.end;
        u.end += extra;
    };
    take(true, u.values);
    take(plan.gradientTexture, u.gradients);
    take(plan.volumeColors && !colors_.empty(), u.colors);
    take(plan.usesLabels() && !labelTex_.empty(), u.labels);
    take(plan.usesLabels() && plan.labelSolid && labels_, u.solid);
    return u;
}

std::vector<std::string> VolumeTextures::brickDefines(const FramePlan& plan) const {
    if (partition_.count < 2) return {};
    const BrickUnits u = brickUnits(plan);
    GLint units = 0;
    glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
    if (u.end > units)
        throw RenderError("the volume in " + std::to_string(partition_.count) + " textures needs " + std::to_string(u.end) +
                          " texture units for this frame; this GPU offers " + std::to_string(units) +
                          ": load it downsampled");
    auto unit = [](int v) { return std::to_string(std::max(v, 0)); };
    return {"VOLUME_BRICKS " + std::to_string(partition_.count), "BRICK_AXIS " + std::to_string(partition_.axis),
            "UNIT_VOLUME_BRICKS " + unit(u.values), "UNIT_GRADIENT_BRICKS " + unit(u.gradients),
            "UNIT_COLOR_BRICKS " + unit(u.colors), "UNIT_LABEL_BRICKS " + unit(u.labels), "UNIT_SOLID_BRICKS " + unit(u.solid)};
}

void VolumeTextures::setBrickUniforms(unsigned program) const {
    if (partition_.count < 2) return;
    std::vector<float> start(partition_.start.begin(), partition_.start.end()), size(partition_.size.begin(), partition_.size.end());
    glProgramUniform1fv(program, glGetUniformLocation(program, "uBrickStart"), partition_.count, start.data());
    glProgramUniform1fv(program, glGetUniformLocation(program, "uBrickSize"), partition_.count, size.data());
}

void VolumeTextures::bind(const FramePlan& plan) {
    if (plan.gradientTexture && (gradients_.empty() || plan.gradientSigma != gradientSigma_)) makeGradients(plan.gradientSigma);
    const BrickUnits u = brickUnits(plan);
    auto bindAll = [&](const std::vector<gl::Texture>& tex, int first, int rest) {
        if (tex.empty()) return;
        glBindTextureUnit(GLuint(first), tex[0].id());
        for (std::size_t b = 1; b < tex.size() && rest >= 0; ++b) glBindTextureUnit(GLuint(rest) + GLuint(b) - 1, tex[b].id());
    };
    bindAll(values_, kUnitVolume, u.values);
    if (plan.gradientTexture) bindAll(gradients_, kUnitGradient, u.gradients);
    bindAll(labelTex_, kUnitLabels, u.labels);
    bindAll(colors_, kUnitColorVolume, u.colors);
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
    if (plan.cubicAxis >= 0 || plan.smooth) cubicBrickRanges(lo, hi);  // B-spline reads reach two voxels out too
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
