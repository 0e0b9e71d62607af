#pragma once
// The parameters of one volumetric halo (Bruckner & Groeller 2007, Section 3) and those shared
// by all halos of a scene. docs/halo-pipeline.md names the stages that use them.
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "halo/Curves.h"
#include "halo/Parameters.h"

namespace halo {

enum class HaloType { Emissive, Occlusive };

/// Positional influence h_p: a sphere around a focus point (world mm) with a soft transition.
struct FocusRegion {
    bool enabled = false;
    glm::dvec3 point{0, 0, 0};
    double radius = param::kFocusRadius.def;          ///< mm; h_p = 1 inside
    double transition = param::kFocusTransition.def;  ///< mm over which h_p falls to 0; 0 is a hard edge
    bool operator==(const FocusRegion&) const = default;
};

/// Depth-dependent halo (after Tao et al., "Opacity volume based halo generation and
/// depth-dependent halos", The Visual Computer 29, 2013): the halo of a structure fades with its
/// depth along the view. Depths are fractions of the volume's depth along the view (0 its front,
/// 1 its back); the field a generation adds is weighted by depthFadeStrength at the depth of the
/// slices whose seeds it adds, so far halos are narrower and fainter, and an emissive halo's
/// colour moves towards farColor (docs/halo-pipeline.md, "Depth fade").
struct DepthFade {
    bool enabled = false;
    double nearDepth = param::kFadeNear.def;           ///< full halo in front of this depth
    double farDepth = param::kFadeFar.def;             ///< farStrength behind this depth; linear in between
    double farStrength = param::kFadeFarStrength.def;  ///< in [0, 1]: halos only shrink with depth
    glm::dvec3 farColor{0.45, 0.5, 0.6};
    double colorAmount = param::kFadeColorAmount.def;  ///< in [0, 1]: how far an emissive halo's colour moves to farColor
    bool operator==(const DepthFade&) const = default;
};
/// How far depth t lies between the fade's near and far depth, in [0, 1].
inline double depthFadeProgress(const DepthFade& f, double t) {
    if (!f.enabled) return 0.0;
    if (!(f.farDepth > f.nearDepth)) return t >= f.farDepth ? 1.0 : 0.0;
    return std::clamp((t - f.nearDepth) / (f.farDepth - f.nearDepth), 0.0, 1.0);
}
/// The weight of the field a halo adds at depth t (1 without a fade).
inline double depthFadeStrength(const DepthFade& f, double t) {
    return 1.0 + (std::clamp(f.farStrength, 0.0, 1.0) - 1.0) * depthFadeProgress(f, t);
}
/// How far an emissive halo's colour has moved to the far colour at depth t.
inline double depthFadeColorMix(const DepthFade& f, double t) {
    return std::clamp(f.colorAmount, 0.0, 1.0) * depthFadeProgress(f, t);
}

/// One label a halo's label influence names: by name (so a preset works on another case segmented
/// with the same atlas), else by value; with a weight in [0, 1].
struct LabelWeight {
    std::string name;  ///< matched first (exact, then ignoring case)
    int value = -1;    ///< used when the name is empty or the map has no such name
    double weight = 1;
    bool operator==(const LabelWeight&) const = default;
};

/// Label influence h_l: when enabled, the halo seeds only inside the labels listed, each with its
/// weight (0 in every other label and the background); multiplied into h_v h_d h_p. The weights
/// are blended trilinearly between voxels, so a label's edge seeds a smooth halo.
struct LabelInfluence {
    bool enabled = false;
    std::vector<LabelWeight> labels;
    bool operator==(const LabelInfluence&) const = default;
};

struct HaloParams {
    bool enabled = true;
    std::string name = "Halo";
    HaloType type = HaloType::Emissive;
    /// h_v over the normalised data value; ignored when linkToTransferFunction is set, in which
    /// case h_v = opacity of the transfer function / its largest opacity.
    Curve valueInfluence;
    bool linkToTransferFunction = false;
    AngularFunction directionalInfluence;
    FocusRegion focus;
    LabelInfluence labelInfluence;
    DepthFade depthFade;
    // The scan lost which exponent is which; we read alpha on the gradient and beta = 32 on the
    // contour term: seeds at contours only, no stripes. alpha is 1, not the paper's 0.125: with
    // 0.125 the noise of a CT's bone and soft tissue (a scaled gradient of 0.05 gives 0.69)
    // seeded contours wherever g.v changes sign (docs/halo-pipeline.md, "Which exponent is which").
    double alpha = param::kAlpha.def;  ///< exponent on the scaled gradient magnitude
    double beta = param::kBeta.def;    ///< exponent on the contour term (1 - |n.v|)
    /// |grad f| (normalised value per voxel) is multiplied by this before the exponent alpha;
    /// 0 means "auto": 1 / Volume gradient reference (see Scene.h, autoGradientScale).
    double gradientScale = param::kGradientScale.def;
    double spread = param::kSpread.def;  ///< d in [0,1]
    ColorRamp profile;         ///< colour and opacity over intensity (0,1]
    double opacityScale = param::kOpacityScale.def;
    /// Whether the halo shows at all (enabled, with some opacity): what the pipeline runs.
    bool draws() const { return enabled && opacityScale > 0; }
    bool operator==(const HaloParams&) const = default;
};

/// The image size halo widths are defined at unless a scene says otherwise (the default output).
constexpr int kDefaultReferenceSize = int(param::kReferenceSize.def);

/// Settings all halos of a scene share.
struct HaloSharedSettings {
    int slicesPerGeneration = int(param::kSlicesPerGeneration.def);  ///< M, where generations is 0
    /// Generations over the depth the slices span (paced by depth): the frame's M is its slices
    /// over this, rounded up, and at least slicesPerGeneration (FramePlan::M). 0: one generation every slicesPerGeneration slices,
    /// the paper's M (what scene files before version 17 and halo-bench table1 use).
    int generations = int(param::kGenerations.def);
    int spreadingPasses = int(param::kSpreadingPasses.def);          ///< N
    /// Depth (voxels) a seeding structure must end by before its halo shows, counted from the
    /// middle of the chunk that seeded it (haloLag). 0 applies each halo field at once.
    double depthWindow = param::kDepthWindow.def;
    /// Generate the halo field at half the frame's resolution (box-averaged seeds, one spreading
    /// pass fewer, read back bilinearly): about a quarter of the generation cost.
    bool halfResolution = false;
    /// The image size (pixels on its shorter side) at which halo widths are defined; rendering
    /// larger puts the halo field at this resolution (box-averaged seeds, read back bilinearly),
    /// rendering smaller drops spreading passes, so the view, a preview and a figure exported at
    /// any size look the same, only sharper. 0: widths in frame pixels whatever the size.
    /// Scenes of version 2 and older without the key get their saved output size (SceneIO).
    int referenceSize = kDefaultReferenceSize;
    bool operator==(const HaloSharedSettings&) const = default;
};

/// Halos a scene may have. They run in groups of four, the RGBA channels of one set of halo
/// images (channel j is component j % 4 of group j / 4); a frame allocates and computes only the
/// groups up to its last active halo.
constexpr int kMaxHalos = 16;
constexpr int kHaloGroupSize = 4;
constexpr int kMaxHaloGroups = kMaxHalos / kHaloGroupSize;
/// One number per halo channel.
using HaloValues = std::array<double, kMaxHalos>;

/// How long a halo field waits, in generations. The field of generation g holds the seeds of the
/// chunk before it, which lie on average half a chunk before that chunk's end, so the depth window
/// W is L = W / D - 1/2 generations (D = M slices of the sample distance): the field waits
/// `generations` = ceil(L), and the update mixes it with the next generation's by
/// `blend` = ceil(L) - L (docs/halo-pipeline.md, "Depth window"). Nothing waits when L <= 0.
struct HaloLag {
    int generations = 0;
    double blend = 0;
};
HaloLag haloLag(const HaloSharedSettings& s, double sampleDistance, int slicesPerGeneration);

} // namespace halo
