#pragma once
// Every number the shaders and the C++ side (GL renderer, CPU reference) must agree on, written
// once. The shader library defines each of them in every shader (shaderConstantDefines() in
// GlBindings.h: the name in capitals without the k, e.g. kTfSize -> TF_SIZE), so a shader never
// spells a number of its own. The GL side's own numbers (texture units, buffer bindings, the
// tile grid) are in GlBindings.h. docs/halo-pipeline.md says where each one is used.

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
/// Where the halo field is at the frame's resolution, the update's mask (halos lie outside their
/// objects) is the seeds filtered by the outer product of (outer, centre, outer) = (1 4 1)/6,
/// edge pixels repeated (docs/halo-pipeline.md, "Seed mask filter"). The seeds are point samples
/// of contour bands about a pixel wide, and the mask cut them into the glow as one-pixel dark
/// lines with stairs; a reduced field's mask is the field pixels' mean seeds read bilinearly.
/// Demo at 384^2 against its 1536^2 render box-downsampled, stripe measure: (1 2 1)/4 17.7,
/// (1 3 1)/5 14.1, (1 4 1)/6 13.1, (1 6 1)/8 14.8, none 21.5 (the skin outline alone).
constexpr double kSeedMaskTapOuter = 1.0 / 6.0;
constexpr double kSeedMaskTapCentre = 4.0 / 6.0;
/// A seed sub-sample offset (in slice steps) below this is the slice's own sample.
constexpr double kSubstepCentre = 1e-6;
/// RenderSettings::surfaceSubsamples: a slice sample whose segment weighs at least this much in
/// the pixel ((1 - the pixel's opacity so far) x the sample's opacity over the step) has its
/// segment sub-sampled. A lighter one would change the pixel by less than this times the
/// change of its colour over the segment. On the CT head's glabella (384^2, stripe measure
/// against sample distance 0.125): 0.05: 2.76/255, 0.02: 1.62, 0.01: 1.07, 0.003: 0.85 (10.1
/// without sub-samples). With 4 at 0.01 the frame without halos costs 1.26-1.42x what it
/// costs without sub-samples on llvmpipe, one halo 1.03-1.10x (bench/README.md's history, session 14).
constexpr double kSurfaceSubsampleWeight = 0.01;

/// Clip planes a scene may have (Clipping::planes).
constexpr int kMaxClipPlanes = 6;

} // namespace halo
