#pragma once
// What a frame does, decided once from the scene and the volume before any sample is taken, and
// read by both implementations (the GL renderer and the CPU reference): which halo channels are
// active and of which kind, their packed parameters, which influences need evaluating, how the
// slices fall into chunks of M, where the halo field lives, and how long fields wait (the depth
// window). docs/halo-pipeline.md follows one halo through the stages that read it.
#include <array>
#include <vector>

#include "halo/FrameSetup.h"
#include "halo/Halo.h"

namespace halo {

class Volume;
class LabelMap;
struct Scene;

/// Rows of the label tables (FramePlan::labelTable), each labelCount RGBA entries indexed by the
/// label map's dense index.
enum LabelRow {
    kLabelRowColor = 0,  ///< rgb: the label's colour times its weight; a: that weight (how much it
                         ///< replaces the transfer function's colour)
    kLabelRowShow = 1,   ///< r: multiplies the transfer function's opacity (0 hidden); g: the
                         ///< opacity the label has at least (LabelStyle::solid)
    kLabelRowHalo = 2,   ///< row kLabelRowHalo + group: h_l of that group's four channels (1 for
                         ///< a channel without label influence)
    kLabelRows = kLabelRowHalo + kMaxHaloGroups
};

/// One halo channel of the frame (channel j % 4 of group j / 4 of the halo images).
struct HaloChannel {
    bool active = false;         ///< enabled with an opacity scale above 0
    bool emissive = true;
    bool linked = false;         ///< h_v follows the transfer function's opacity
    double alpha = 0, beta = 0;  ///< exponents on the scaled gradient and the contour term
    double gradientScale = 1;    ///< resolved: "auto" replaced by the volume's scale
    double hdMean = 1;           ///< h_d where the projected normal vanishes
    double opacityScale = 0;     ///< 0 for an inactive channel
    double spread = 0;           ///< d, clamped to [0, 1]
    bool needsValueTable = false;      ///< h_v is neither linked nor the constant 1
    bool needsDirectionTable = false;  ///< h_d is not constant
    HaloParams params;           ///< the curves, focus and profile as the scene has them
};

struct FramePlan {
    FrameSetup setup;
    std::array<HaloChannel, kMaxHalos> halos;
    int occlusiveMask = 0, emissiveMask = 0;  ///< bit j: channel j is active and of that kind
    /// Groups of four channels the frame's halo images hold: up to the last active channel's
    /// (1 without halos). Groups beyond it are neither allocated nor computed.
    int groups = 1;
    /// Components a texel of the halo images holds: with one group, R, RG or RGBA as far as its
    /// last active channel (4 with more groups). A frame of one halo so reads and writes a
    /// quarter of the bytes (a halo frame 6-10% faster on llvmpipe, bench/README.md).
    int components = 4;
    bool valueTables = false, directionTables = false, anyFocus = false;
    bool anyDepthFade = false;  ///< some active channel's halo fades with depth (DepthFade)
    int M = 1;             ///< slices per chunk (slicesPerGeneration; all of them when no halo is active)
    int chunks = 0;        ///< slab passes
    int lag = 0;           ///< generations a field waits (the depth window; haloLag)
    double lagBlend = 0;   ///< how much of the next generation's field the update mixes in
    int seedSubsteps = 1;  ///< seed samples per slice
    int surfaceSubsamples = 1;  ///< RenderSettings::surfaceSubsamples, clamped
    bool seedCrossings = false;  ///< seeds also at the contour crossings between slices
    /// Bit j: channel j's profile is box-filtered over each pixel's field footprint (the scene
    /// asks and the channel's profile is changed by it: profileNeedsFilter).
    int filterMask = 0;
    bool profileFilter() const { return filterMask != 0; }
    /// Sigma (voxels, per index axis) of the Gaussian the gradients are taken from; 0: raw values.
    glm::dvec3 gradientSigma{0};
    /// GL: gradients from the per-voxel gradient texture (the scene asks, or they are smoothed).
    bool gradientTexture = true;
    /// The index axis values and gradients are read along with Catmull-Rom (bilinear across
    /// it; RenderSettings::reconstruction cubic-slices); -1: trilinear.
    int cubicAxis = -1;
    /// Values and gradients read with the uniform cubic B-spline along every axis (8 trilinear
    /// reads; RenderSettings::reconstruction smooth).
    bool smooth = false;
    bool smoothedGradients() const { return glm::any(glm::greaterThan(gradientSigma, glm::dvec3(0))); }
    double termination = 1;  ///< opacity at which rays stop (never while a halo is active)
    /// Opacity from which a ray's later samples are neither shaded nor composited, though with
    /// halos they still seed (render.earlyTermination; docs/halo-pipeline.md, "Colour
    /// termination"): what they would add lies behind that opacity, at most 1 - it of a channel.
    double colorTermination = 1;
    /// With halos: the opacity at which whole tiles stop, once their neighbours within the
    /// halos' reach are as opaque (SlabPass; 2 without halos).
    double tileTermination = 2;
    double tfMaxAlpha = 0;   ///< the transfer function's largest opacity (linked h_v)
    HaloFieldLayout field;   ///< where the halo field lives and its spreading passes
    /// Seeds fade in over this distance (mm) from every cut surface (the crop box, which is the
    /// volume's box unless cropped, and the clip planes): the halos' reach, 2^N + 1 frame pixels,
    /// at the depth of the volume's centre. 0 when the scene lets cut faces seed halos.
    double cutFade = 0;
    /// Labels (a label map loaded): bit j, channel j's seeds are weighted by its label influence;
    /// labelDisplay, some label is hidden, tinted or recoloured. Both need labelTable, read at a
    /// sample by blending the entries of its 8 nearest voxels' labels trilinearly.
    int labelMask = 0;
    bool labelDisplay = false;
    int labelCount = 0;
    std::vector<glm::dvec4> labelTable;  ///< kLabelRows x labelCount, row-major

    /// Some label is solid (LabelStyle::solid): its surface is shaded with the normal of
    /// solidField, not the tissue's.
    bool labelSolid = false;

    /// The volume's own colours replace the transfer function's (a colour volume, and the scene
    /// uses them: RenderSettings::volumeColors); the opacity still comes from the transfer function.
    bool volumeColors = false;

    bool usesLabels() const { return labelMask != 0 || labelDisplay; }

    bool anyHalo() const { return (occlusiveMask | emissiveMask) != 0; }
    /// Slices [chunkFirst(g), chunkLast(g)] make chunk g.
    int chunkFirst(int g) const { return g * M; }
    int chunkLast(int g) const { return std::min(setup.sliceCount, (g + 1) * M) - 1; }
    /// The depth (fraction of the volume's depth along the view, DepthFade) of the generation
    /// that follows chunk g: the centre of that chunk's slices, whose seeds it adds.
    double generationDepth(int g) const {
        return setup.sliceCount > 0 ? 0.5 * (chunkFirst(g) + chunkLast(g) + 1) / setup.sliceCount : 0.0;
    }
    /// Per channel, the weight of the field and the colour mix of the generation after chunk g.
    HaloValues depthFadeStrengths(int g) const {
        HaloValues w;
        w.fill(1.0);
        for (int j = 0; j < kMaxHalos; ++j)
            if (halos[j].active) w[j] = depthFadeStrength(halos[j].params.depthFade, generationDepth(g));
        return w;
    }
    HaloValues depthFadeColorMixes(int g) const {
        HaloValues m{};
        for (int j = 0; j < kMaxHalos; ++j)
            if (halos[j].active && halos[j].emissive) m[j] = depthFadeColorMix(halos[j].params.depthFade, generationDepth(g));
        return m;
    }
};

/// The solid labels' field for shading: each voxel's least opacity (its label's LabelStyle::solid)
/// blurred with a Gaussian of sigma 1 voxel (radius 2, clamped at the edges), so the normal of a
/// solid label follows its shape, not the voxel staircase of the label map. Voxel order as the
/// volume's; sampled trilinearly with central differences one voxel apart, like the values.
std::vector<float> solidLabelField(const LabelMap& labels, const FramePlan& plan);

/// Whether box-filtering `profile` over a footprint (the profile filter, which reads it as 0
/// below 0) changes it: not where it is one linear piece over [0,1] starting transparent, except
/// within half a footprint of 1 (measured: at most 4.4/255 in a figure, test_halos.cpp).
bool profileNeedsFilter(const ColorRamp& profile);

/// The slices a chunk holds (FramePlan::M) for a frame of `sliceCount` slices: with
/// HaloSharedSettings::generations G > 0, the larger of the scene's M and ceil(sliceCount / G),
/// so a frame runs at most G generations (G - 1 between its chunks) whatever its sample distance
/// and the volume's size, and never more than with M (the look is invariant in M:
/// tests/test_invariance.cpp); else the scene's M. Both clamped to the range of M (Parameters.h).
int slicesPerGeneration(const HaloSharedSettings& s, int sliceCount);

/// The plan of a width x height frame (a window of a larger image if `window` says so).
/// `labels` is the scene's label map when one is loaded (used while the scene names a label
/// file, LabelSettings::any): a halo limited to labels is inactive without one (it could seed
/// nothing).
/// `autoGradientScale` is the volume's automatic gradient scale when the caller has it cached;
/// below 0 it is computed when a halo needs it.
FramePlan makeFramePlan(const Scene& scene, const Volume& volume, int width, int height,
                        double autoGradientScale = -1, const FrameWindow& window = {},
                        const LabelMap* labels = nullptr);

} // namespace halo
