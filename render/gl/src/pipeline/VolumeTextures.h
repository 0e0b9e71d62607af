#pragma once
// The volume on the GPU: normalised 16-bit values, a colour volume's colours, the per-voxel
// gradients (made on first use), and the value range of every 8^3 brick for empty-space skipping.
#include <cstdint>
#include <memory>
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

class VolumeTextures {
public:
    /// Uploads `volume`. Throws RenderError when it exceeds `max3DTextureSize` on an axis or GPU
    /// memory; the previous volume stays in place then.
    void upload(std::shared_ptr<const Volume> volume, int max3DTextureSize);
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
    void bind(bool gradients, glm::dvec3 sigma);

    /// Empty-space skipping: the part of the box (texture coordinates) holding the bricks whose
    /// values can be visible (the transfer function's opacity) or seed an active halo. Rays
    /// clipped to it lose no colour and no seed. Returns false when no brick is used.
    bool occupiedBox(const BrickOccupancy& occupancy, glm::dvec3& lo, glm::dvec3& hi) const;
    /// The bricks whose values can be visible (the transfer function's opacity, or a solid
    /// label's) or seed an active halo under `plan`'s tables.
    BrickOccupancy occupancy(const LookupTables& luts, const FramePlan& plan) const;

private:
    void buildBricks();

    static constexpr int kBrick = 8;
    std::shared_ptr<const Volume> volume_;
    gl::Texture values_, gradients_, labelTex_;
    gl::Texture colors_;  // a colour volume's colours (RGB8), else none
    std::shared_ptr<const LabelMap> labels_;
    gl::Texture solidTex_;
    std::vector<float> solidKey_;  // the per-label solid values solidTex_ was made of
    std::vector<std::uint16_t> texels_;  // the uploaded values, kept to build the gradients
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
