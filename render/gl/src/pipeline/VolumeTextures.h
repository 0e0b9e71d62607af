#pragma once
// The volume on the GPU: normalised 16-bit values, a colour volume's colours, the per-voxel
// gradients (made on first use), and the value range of every 8^3 brick for empty-space skipping.
// A volume past the GL's 3D texture size on an axis, or past the memory budget of one texture,
// is held as several textures along one axis (VolumePartition; shaders/bricks.glsl reads
// across them).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gl/GLObjects.h"

namespace halo {
class Volume;
class LabelMap;
struct FramePlan;
}

namespace halo::pipeline {

class LookupTables;

/// Which bricks of the volume can show or seed (VolumeTextures::occupancy): brick (i, j, k) spans
/// texture coordinates [i, i + 1] x [j, j + 1] x [k, k + 1] times `size`, and a trilinear sample
/// anywhere in that span reads only values its range holds.
struct BrickOccupancy {
    glm::ivec3 bricks{0};
    glm::dvec3 size{0};              ///< a brick's extent in texture coordinates
    std::vector<std::uint8_t> used;  ///< x fastest
    bool at(glm::ivec3 b) const { return used[std::size_t(b.x) + std::size_t(bricks.x) * (std::size_t(b.y) + std::size_t(bricks.y) * b.z)] != 0; }
};

/// How the volume's textures are split: `count` bricks along index axis `axis`; brick b holds
/// the voxels start[b] .. start[b] + size[b] - 1 of that axis and shares its last one with brick
/// b + 1, so a trilinear read between two voxels finds both in one brick (a gradient brick also
/// holds one voxel beyond each end, its ghosts). One brick: the plain textures.
struct VolumePartition {
    int axis = 2;
    int count = 1;
    std::vector<int> start, size;
};

/// What one texture may be: at most `maxSize` texels per axis (the GL's GL_MAX_3D_TEXTURE_SIZE
/// or less) and `budgetBytes` bytes (the largest, the gradients' RGBA16F, counts).
struct TextureLimits {
    int maxSize = 2048;
    std::size_t budgetBytes = std::size_t(1) << 30;
};

/// The partition of a volume of `dims` under `limits`: one brick when every texture fits, else
/// the fewest bricks along one axis (the one past the size limit, or the longest). Throws
/// RenderError naming the dims and the limit when no split along one axis fits.
VolumePartition partitionVolume(glm::ivec3 dims, const TextureLimits& limits);

/// The first texture unit of the bricks 1 .. count - 1 of each kind a frame reads (bricks.glsl's
/// UNIT_*_BRICKS), from kUnitFirstBrick on; -1 for a kind the frame does not read.
struct BrickUnits {
    int values = -1, gradients = -1, colors = -1, labels = -1, solid = -1;
    int end = 0;  ///< one past the last unit used
};

class VolumeTextures {
public:
    /// Uploads `volume`, partitioned under `limits`. Throws RenderError when no partition fits
    /// or GPU memory runs out; the previous volume stays in place then.
    void upload(std::shared_ptr<const Volume> volume, const TextureLimits& limits);
    /// Called with what is being made ("uploading", "gradients") and the fraction done, while
    /// the volume's textures are converted and uploaded brick by brick.
    std::function<void(const char*, double)> progress;
    const VolumePartition& partition() const { return partition_; }
    /// Bytes of the textures held now (values, colours, gradients, labels, solid field).
    std::size_t textureBytes() const;
    /// The units a frame of `plan` reads its bricks from, and the defines and uniforms of
    /// bricks.glsl for it (none for one brick).
    BrickUnits brickUnits(const FramePlan& plan) const;
    std::vector<std::string> brickDefines(const FramePlan& plan) const;
    void setBrickUniforms(unsigned program) const;
    const Volume* volume() const { return volume_.get(); }
    /// The automatic gradient scale of the volume (Scene.h, autoGradientScale), computed once.
    double autoGradientScale() const { return autoGradientScale_; }

    /// Uploads a label map on the volume's grid (dense indices, R16UI); null removes it. Throws
    /// RenderError when its grid is not the volume's or GPU memory runs out (the previous stays).
    void uploadLabels(std::shared_ptr<const LabelMap> labels);
    const LabelMap* labels() const { return labels_.get(); }

    /// The solid labels' field of `plan` (solidLabelField), made when the labels' solid values
    /// change, bound to its unit. Only when the plan has solid labels.
    void bindSolidField(const FramePlan& plan);

    /// Binds the values (and, when `gradients` is set, the gradients of the values smoothed with
    /// `sigma` voxels per axis, made on first use and again when sigma changes).
    void bind(const FramePlan& plan);

    /// Empty-space skipping: the part of the box (texture coordinates) holding the bricks whose
    /// values can be visible (the transfer function's opacity) or seed an active halo. Rays
    /// clipped to it lose no colour and no seed. Returns false when no brick is used.
    bool occupiedBox(const BrickOccupancy& occupancy, glm::dvec3& lo, glm::dvec3& hi) const;
    /// The bricks whose values can be visible (the transfer function's opacity, or a solid
    /// label's) or seed an active halo under `plan`'s tables.
    BrickOccupancy occupancy(const LookupTables& luts, const FramePlan& plan) const;

private:
    void buildBricks();
    void makeGradients(glm::dvec3 sigma);

    static constexpr int kBrick = 8;
    std::shared_ptr<const Volume> volume_;
    VolumePartition partition_;
    // One texture a brick of each kind (empty: the kind is not held).
    std::vector<gl::Texture> values_, gradients_, labelTex_;
    std::vector<gl::Texture> colors_;  // a colour volume's colours (RGB8), else none
    std::shared_ptr<const LabelMap> labels_;
    std::vector<gl::Texture> solidTex_;
    std::vector<float> solidKey_;  // the per-label solid values solidTex_ was made of
    double autoGradientScale_ = 1;
    glm::dvec3 gradientSigma_{0};  // the smoothing gradients_ was made with
    // Min and max uploaded value of each brick, over the brick and a one-voxel apron (what
    // trilinear samples inside the brick can read).
    glm::ivec3 bricks_{0};
    std::vector<std::uint16_t> brickMin_, brickMax_;
    // The ranges a cubic-slices frame (FramePlan::cubicAxis) can read in each brick.
    void cubicBrickRanges(std::vector<std::uint16_t>& lo, std::vector<std::uint16_t>& hi) const;
};

} // namespace halo::pipeline
