#pragma once
// The GL side's numbers: the texture unit of each texture, the shader storage buffer bindings and
// the tile grid of halo generation; and the shader header that defines them and every number of
// PipelineConstants.h in each shader (the name in capitals without the k, e.g. kUnitVolume ->
// UNIT_VOLUME). The CPU reference needs none of them, so they live with the renderer.
#include <string>
#include <vector>

#include "halo/PipelineConstants.h"

namespace halo {

/// Texture units. Each texture of a frame has one unit in every program that reads it, so a
/// pass binds only what changes between passes (the ping-pong targets) and never restores.
enum TextureUnit : int {
    kUnitVolume = 0,        ///< normalised values, R16, trilinear
    kUnitTf = 1,            ///< transfer function
    kUnitColor = 2,         ///< premultiplied colour so far (slab, update and final passes read it)
    kUnitAccumulated = 3,   ///< running max A of the halo fields
    kUnitProfile = 4,       ///< halo profiles
    kUnitHv = 5,
    kUnitHd = 6,
    kUnitSliceRange = 7,    ///< first and last plane per pixel
    kUnitGradient = 8,      ///< per-voxel central differences (precomputed gradients)
    kUnitSeedReduced = 9,   ///< S at the field's resolution (a reduced field's mask)
    kUnitField = 10,        ///< the halo field an update applies
    kUnitSeed = 11,         ///< the cumulative seed image S
    kUnitChunkSeed = 12,    ///< the seeds of the current chunk alone
    kUnitSpreadIn = 13,     ///< the previous spreading pass's output
    kUnitH0 = 14,           ///< the seed gradient H0
    kUnitLabels = 15,       ///< the label map's dense indices, R16UI, nearest
    kUnitLabelTable = 16,   ///< the label tables (FramePlan::labelTable), kLabelRows rows
    kUnitSolidField = 17,   ///< the solid labels' blurred field (solidLabelField), R32F, trilinear
    kUnitColorVolume = 18,  ///< a colour volume's colours, RGB8, trilinear
    kUnitFieldNext = 19,    ///< the field an update mixes with the one it applies (FramePlan::lagBlend)
    kUnitPrevPoint = 20,    ///< the value and gradient of each pixel's last slice sample (seed crossings)
    kUnitAccumulatedNew = 21,  ///< the new A, for the second pass of a two-pass update (HaloPasses::apply)
    /// A partitioned volume's bricks after the first of each kind (VolumeTextures::brickUnits):
    /// the units from here on, as many as the frame reads.
    kUnitFirstBrick = 22,
};

/// The most textures of each kind a partitioned volume is split into (VolumePartition; each
/// brick after the first takes a texture unit of its own from kUnitFirstBrick on).
constexpr int kMaxVolumeBricks = 8;

/// Halo generation limited to where the seeds changed works on square tiles of this many frame
/// pixels: the merge marks the tiles where S grew, each generation pass redraws those tiles and
/// their neighbours within its reach; the slab pass draws the tiles its chunk has samples in.
/// 8 (against 16) halves what the generation and the update draw (halo-bench table1, bench/README.md).
constexpr int kGenerationTile = 8;
/// The merge marks where S grew on a finer grid of squares of this many pixels (kGenerationTile
/// / 2), so the reach a pass redraws is grown from the marks at that precision before it is
/// rounded out to whole tiles (HaloPasses::grownTiles).
constexpr int kSeedMark = kGenerationTile / 2;
/// Shader storage buffer bindings.
enum BufferBinding : int {
    kBufferDirtyTiles = 0,  ///< one uint a square of kSeedMark pixels: did S grow there since the last generation?
    kBufferOpenTiles = 1,   ///< one uint a tile: is a pixel there below the termination opacity?
    // The tile lists built on the GPU (pipeline/GpuTileLists.h):
    kBufferTileCommands = 2,  ///< one DrawArraysIndirectCommand a list
    kBufferTilePoints = 3,    ///< the lists' tile centres (the points tiles.vert draws)
    kBufferTileState = 4,     ///< per tile: opaque, drawn, slice range, generation history; the marks' distances
    kBufferTileStats = 5,     ///< stopped tiles and the lists' counts, read once a frame
};
/// The most spreading passes whose tile lists the GPU builds (more: the CPU builds them).
constexpr int kMaxTilePasses = 16;

/// "NAME VALUE" for every constant here and in PipelineConstants.h, for the shader library's header.
std::vector<std::string> shaderConstantDefines();

} // namespace halo
