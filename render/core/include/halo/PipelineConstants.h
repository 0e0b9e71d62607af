#pragma once
// Every number the shaders and the C++ side (GL renderer, CPU reference) must agree on, written
// once. The shader library defines each of them in every shader (shaderConstantDefines(): the
// name in capitals without the k, e.g. kTfSize -> TF_SIZE, kUnitVolume -> UNIT_VOLUME), so a
// shader never spells a number of its own. docs/halo-pipeline.md says where each one is used.
#include <string>
#include <vector>

namespace halo {

// Lookup-table sizes (entries; the shaders read entry i at (i + 0.5) / size).
constexpr int kTfSize = 4096;       ///< transfer function over the normalised value
constexpr int kHvSize = 1024;       ///< value influences h_v of the four halos
constexpr int kHdSize = 3600;       ///< directional influences h_d over a full turn
constexpr int kProfileSize = 256;   ///< halo profiles over intensity (0, 1], one row a halo

/// Squared length of the projected eye-space normal below which the direction is undefined and
/// h_d takes its mean value instead.
constexpr double kDirectionEpsilon = 1e-6;
/// Gradient magnitude (normalised value per voxel) below which a sample has no normal: no
/// shading, and the contour term sees |n.v| = 1.
constexpr double kGradientEpsilon = 1e-6;
/// Cap of the seed's edge term (docs/halo-pipeline.md, "Seed"): influences of 1/kSeedEdgeCap or
/// more give full seeds on strong edges.
constexpr double kSeedEdgeCap = 16.0;
/// The profile's opacity fades in linearly over intensity [0, 1/kProfileFade] so that t = 0 is
/// transparent without a jump.
constexpr double kProfileFade = 256.0;
/// The emissive channels' increases in one update are composited together as media mixed over
/// the chunk (docs/halo-pipeline.md, "Update"): a channel's optical depth is -log(max(keep, this)),
/// keep = 1 - its increase, so an increase to full opacity has a finite depth that dwarfs the rest.
constexpr double kEmissiveMixMinKeep = 1e-30;
/// guardedPow(x, e) = exp2(clamp(e * log2(max(x, kPowMinBase)), kPowMinExponent, kPowMaxExponent)).
constexpr double kPowMinBase = 1e-30;
constexpr double kPowMinExponent = -126.0;
constexpr double kPowMaxExponent = 100.0;
/// The spreading pass's 3x3 Gaussian is the outer product of (outer, centre, outer) = (1 2 1)/4
/// (Section 3.2 of the paper).
constexpr double kSpreadTapOuter = 0.25;
constexpr double kSpreadTapCentre = 0.5;
/// The profile filter's least width (intensity): one profile table entry, so every lookup is a
/// box filter over at least the table's own resolution.
constexpr double kProfileFilterMin = 1.0 / (kProfileSize - 1);
/// A seed sub-sample offset (in slice steps) below this is the slice's own sample.
constexpr double kSubstepCentre = 1e-6;
/// RenderSettings::surfaceSubsamples: a slice sample whose segment weighs at least this much in
/// the pixel ((1 - the pixel's opacity so far) x the sample's opacity over the step) has its
/// segment sub-sampled. A lighter one would change the pixel by less than this times the
/// change of its colour over the segment. On the CT head's glabella (384^2, stripe measure
/// against sample distance 0.125): 0.05: 2.76/255, 0.02: 1.62, 0.01: 1.07, 0.003: 0.85 (10.1
/// without sub-samples). With 4 at 0.01 the frame without halos costs 1.26-1.42x what it
/// costs without sub-samples on llvmpipe, one halo 1.03-1.10x (bench/README.md, session 14).
constexpr double kSurfaceSubsampleWeight = 0.01;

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
};

/// Clip planes a scene may have (Clipping::planes).
constexpr int kMaxClipPlanes = 6;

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
};

/// "NAME VALUE" for every constant above, for the shader library's header.
std::vector<std::string> shaderConstantDefines();

} // namespace halo
