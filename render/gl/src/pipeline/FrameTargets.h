#pragma once
// The images a frame works on, made when the frame size (or the field's, or the number of halo
// groups) changes. Every halo image (A, S, the chunk's seeds, the field targets, the depth
// window) is an array texture of one layer a group of four halo channels (FramePlan::groups;
// a plain 2D texture for one group, see shaders/halo_images.glsl):
// - colour I and accumulated halo field A, each a ping-pong pair (a pass reads one, writes the other);
// - the cumulative seed image S and the seeds of the current chunk;
// - the halo field targets (H0, one target for each spreading pass's H_i, S at the field's
//   resolution): every H_i stays valid for the current S, so a generation limited to where S
//   changed can keep the rest of each;
// - the dirty-tile buffer (where S grew since the last generation);
// - the depth window: a ring of fields waiting to be applied;
// - the per-pixel slice ranges (recomputed only when the view changes);
// - the output (colour over the background).
#include <cstdint>
#include <vector>

#include "gl/GLObjects.h"
#include "halo/FrameSetup.h"
#include "halo/GlBindings.h"

namespace halo::pipeline {

struct BrickOccupancy;

class FrameTargets {
public:
    /// (Re)makes the frame targets for width x height with `groups` layers of halo images of
    /// `components` channels a texel (1, 2 or 4; FramePlan::components).
    void ensure(int width, int height, int groups = 1, int components = 4);
    /// (Re)makes the halo field targets for `layout`.
    void ensureField(const HaloFieldLayout& layout);
    /// Makes the previous-point image and the slab framebuffers that write it too (prevFbo).
    void ensurePrevPoint();
    /// Makes sure the depth window's ring holds `lag` fields of the field's size.
    void ensureDepthWindow(int lag);
    /// Clears colour and seeds (and, with halos, the fields) for a new frame.
    void clearForFrame(bool halos);
    /// Uploads the first and last plane of every pixel's ray under `clipped` (the frame's setup
    /// narrowed to the occupied box), narrowed further, when `occupancy` is given, to the span
    /// from the first to the last used brick the ray meets; unless the last upload was for the
    /// same rays and bricks.
    void updateSliceRanges(const FrameSetup& clipped, const BrickOccupancy* occupancy);
    /// The slice samples of the last ranges uploaded: the sum of every ray's range.
    double raySamples() const { return raySamples_; }

    int width() const { return w_; }
    int height() const { return h_; }
    int groups() const { return groups_; }
    int components() const { return components_; }
    /// The GL target of the halo images: an array texture with more than one group.
    GLenum haloTarget() const { return groups_ > 1 ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D; }
    const HaloFieldLayout& fieldLayout() const { return field_; }

    // Ping-pong: colour[ci] and acc[ai] hold the current images; a pass writes the others and
    // then flips its index.
    gl::Texture color[2], acc[2];
    int ci = 0, ai = 0;
    gl::Framebuffer slabFbo[2];       ///< writes color[k] and seedChunk's layers
    gl::Framebuffer slabMergeFbo[2];  ///< writes color[k] and seed's layers (the slab merges its seeds)
    gl::Framebuffer updateFbo[2][2];  ///< [a][c]: writes acc[a]'s layers and color[c]
    gl::Framebuffer accFbo[2];        ///< writes acc[a]'s layers (an update without emissive halos)
    gl::Framebuffer colorFbo[2];      ///< writes color[c] alone (the composite of a two-step update)
    /// RGBA32F: the value and the world gradient of each pixel's last slice sample so far, the
    /// previous point of the next chunk's first seed crossing (ensurePrevPoint).
    gl::Texture prevPoint;
    gl::Framebuffer slabPrevFbo[2], slabMergePrevFbo[2];  ///< slabFbo, slabMergeFbo with prevPoint last
    gl::Texture seed, seedChunk;
    gl::Framebuffer mergeFbo;         ///< writes seed
    gl::Texture h0, seedReduced;
    gl::Framebuffer gradFbo;          ///< writes h0 and seedReduced (the update's mask: the reduced or the filtered S)
    std::vector<gl::Texture> spread;  ///< H_i of spreading pass i in spread[i - 1]
    std::vector<gl::Framebuffer> spreadFbo;
    gl::Buffer dirtyTiles;            ///< one uint a square of kSeedMark pixels (marksX x marksY)
    int marksX() const { return tilesX * (kGenerationTile / kSeedMark); }
    int marksY() const { return tilesY * (kGenerationTile / kSeedMark); }
    gl::Buffer openTiles;             ///< one uint a tile: a pixel below the tile termination opacity
    int tilesX = 0, tilesY = 0;
    std::vector<gl::Texture> pending; ///< the depth window's ring
    std::vector<gl::Framebuffer> pendingFbo;  ///< writes pending[k]'s layers (GPU tile lists' copies)
    gl::Texture sliceRange;           ///< RG32I: first and last plane per pixel
    /// Per tile of kGenerationTile pixels (tilesX x tilesY): the least first and the greatest
    /// last plane of its pixels' rays (first > last: no ray of the tile meets the volume).
    std::vector<std::int32_t> tileFirst, tileLast;
    gl::Texture out;
    gl::Framebuffer outFbo;
    GLuint lastField = 0;             ///< the texture holding the last generated field

private:
    int w_ = 0, h_ = 0, groups_ = 0, components_ = 4;
    HaloFieldLayout field_;
    int fieldGroups_ = 0, fieldComponents_ = 0;
    int fw_ = 0, fh_ = 0;
    int pendingW_ = 0, pendingH_ = 0;
    std::vector<std::int32_t> rangeData_;
    std::vector<double> rangeKey_;  // the rays the ranges were computed for
    std::vector<std::uint8_t> rangeBricks_;  // and the used bricks (none: the box only)
    double raySamples_ = 0;
};

} // namespace halo::pipeline
