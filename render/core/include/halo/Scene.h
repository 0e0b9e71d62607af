#pragma once
// Everything that defines a figure except the voxels: what volume, how it is classified, lit,
// seen, and which halos it carries.
#include <optional>
#include <string>
#include <vector>

#include "halo/Camera.h"
#include "halo/Curves.h"
#include "halo/Halo.h"
#include "halo/PipelineConstants.h"
#include "halo/Volume.h"

namespace halo {

class Volume;

/// The largest downsampling factor a scene records (halo-render --downsample's range).
constexpr int kMaxSceneDownsample = 16;

/// Where the scene's volume comes from.
struct VolumeSource {
    /// "demo" for the built-in phantom; otherwise empty and `path` names a file or folder.
    std::string builtin = "demo";
    int demoSize = 192;
    /// Absolute, or relative to the scene file's folder when read from a file.
    std::string path;
    /// Where the index axes i, j, k point, as three letters of L/R, P/A, S/I (e.g. "LPI" for
    /// slices that run head to toe); replaces the file's direction matrix. Empty: the file's.
    std::string orientation;
    /// DICOM: the SeriesInstanceUID of the series to load from a folder, tree or patient CD that
    /// holds several (empty: the file's own series, else the largest).
    std::string series;
    /// Colour volumes: what the scalar values (the transfer function's opacity, the halos'
    /// seeds) are made of; ignored for scalar volumes (scene version 8).
    ColorScalar colorScalar = ColorScalar::Luminance;
    /// A file's volume loaded downsampled by this factor per axis (1 to kMaxSceneDownsample;
    /// 1: full resolution), for speed or a small GPU (scene version 14; older files read 1).
    int downsample = 1;
    bool operator==(const VolumeSource&) const = default;
};

struct Lighting {
    double ambient = param::kAmbient.def;
    double diffuse = param::kDiffuse.def;
    double specular = param::kSpecular.def;
    double shininess = param::kShininess.def;
    bool operator==(const Lighting&) const = default;
};

constexpr double kAutoGradientSmoothing = param::kGradientSmoothing.def;
/// The largest gradient smoothing sigma a scene may ask for (mm).
constexpr double kMaxGradientSmoothing = param::kGradientSmoothing.hi;

/// How values (and the gradients' differences) are read between voxels. Trilinear draws
/// terraces on the bone of thick slices (the interpolant creases at every slice); Catmull-Rom along
/// the index axis of the largest spacing (bilinear across it) is C1 there, so isosurfaces and
/// normals run smoothly from slice to slice. Auto: cubic-slices for exports of a scan whose
/// slice spacing (the largest) is at least kCubicSlicesAnisotropy times both others, linear in
/// the view (resolveExportReconstruction). Catmull-Rom interpolates the slices, so what the
/// slices alias (a skull inclined to them, sampled every 2 mm) still shows as thin lines at the
/// slice spacing, and trilinear's creases between voxels along the view draw rings where a surface
/// faces the viewer: Smooth is the uniform cubic B-spline along every axis (C2, from 8 trilinear
/// reads), which damps both (it smooths by about half a voxel; docs/halo-pipeline.md,
/// "Smooth reconstruction"). Auto exports use it where they used cubic-slices (scene version 18).
enum class Reconstruction { Auto, Linear, CubicSlices, Smooth };
/// Auto's threshold: the CT head (1 1 2 mm), a clinical CT of 0.96 x 0.96 x 1.5 mm (1.56) and
/// the MR series (1.016 x 1.016 x 4.8) qualify; a scan with nearly cubic voxels keeps its
/// trilinear look.
constexpr double kCubicSlicesAnisotropy = 1.3;

struct RenderSettings {
    /// Object sample distance between slices, in voxels of the smallest spacing.
    double sampleDistance = param::kSampleDistance.def;
    bool shading = param::kShading.def != 0;
    Lighting lighting;
    glm::dvec4 background{1, 1, 1, 1};  ///< straight RGBA
    bool transparentBackground = param::kTransparentBackground.def != 0;
    /// Stop a ray once its accumulated opacity reaches this (1 disables early termination).
    double earlyTermination = param::kEarlyTermination.def;
    /// GL only: read gradients from a per-voxel central-difference texture (one fetch instead
    /// of six; the same values up to half-float precision).
    bool precomputedGradients = param::kPrecomputedGradients.def != 0;
    /// Seed samples per slice (1: the slice's own sample only). More find the thin contours that
    /// fall between slices, without the colour's cost of a smaller sample distance; the seed
    /// crossings below find them for less (3 was the default before scene version 9). With the
    /// crossings, the extra points lie on the segment before each slice sample and the crossings
    /// are looked for between every two consecutive points, so n sub-steps at Δs seed as Δs / n.
    int seedSubsteps = int(param::kSeedSubsteps.def);
    /// Also seed at each contour crossing between two consecutive slices: where the component
    /// of the gradient along the ray changes sign, the inputs of the seed interpolated linearly
    /// to the crossing, where the contour term peaks (docs/halo-pipeline.md, "Seed crossings").
    bool seedCrossings = param::kSeedCrossings.def != 0;
    /// Sub-samples of a surface segment (1: none). Where a slice sample's segment weighs at least
    /// kSurfaceSubsampleWeight in the pixel (its opacity over the step, transfer function and
    /// labels applied, times what the pixel lets through), the segment from the
    /// previous slice's sample to it is composited as this many sub-samples, each classified and
    /// shaded at its own point: the slices no longer draw rings on surfaces that face the viewer
    /// (visible at large figure sizes). The halos' seeds stay at the slice samples. Scene version
    /// 10, 4 by default since version 11; older files without it read as 1
    /// (docs/halo-pipeline.md, "Smoothed gradients").
    int surfaceSubsamples = int(param::kSurfaceSubsamples.def);
    /// Box-filter each halo's profile over the intensity its field spans within a pixel, so a
    /// sharp-border profile draws an anti-aliased line, not a chain of pixels.
    bool profileFilter = param::kProfileFilter.def != 0;
    /// Gradients for shading and seeding from the values smoothed by a Gaussian of this sigma
    /// (mm, along every axis; 0: the raw values' central differences). Negative: automatic from
    /// the voxel spacing (autoGradientSmoothing), so the terraces of thick slices neither shade
    /// nor seed contour halos.
    double gradientSmoothing = kAutoGradientSmoothing;
    /// Colour volumes: their own colours replace the transfer function's (its opacity stays);
    /// off, the transfer function colours them as a scalar volume (scene version 8).
    bool volumeColors = param::kVolumeColors.def != 0;
    /// Scene version 14.
    Reconstruction reconstruction = Reconstruction::Auto;
    bool operator==(const RenderSettings&) const = default;
};

/// A cut: removes the half-space its normal points into (world mm, the volume's box centred at
/// the origin).
struct ClipPlane {
    glm::dvec3 point{0, 0, 0};
    glm::dvec3 normal{0, -1, 0};
    bool enabled = true;
    bool operator==(const ClipPlane&) const = default;
};

constexpr int kMaxSeedSubsteps = int(param::kSeedSubsteps.hi);
constexpr int kMaxSurfaceSubsamples = int(param::kSurfaceSubsamples.hi);

/// Cutaways: a crop box and clip planes. Rays, seeds and picking see only what is kept, in the
/// GL renderer and the CPU reference alike (both take their ray segments from FrameSetup).
struct Clipping {
    /// Crop box as fractions of the volume's box along its index axes i, j, k.
    glm::dvec3 cropLo{0, 0, 0}, cropHi{1, 1, 1};
    std::vector<ClipPlane> planes;  ///< at most kMaxClipPlanes
    /// Whether what a cut (the volume's own box, the crop box, a clip plane) slices through
    /// seeds halos along the cut. Off: seeds fade out towards every cut surface over the halos'
    /// reach, so the edges of things the scan or a cutaway cuts (a head rest, the neck at the
    /// bottom of the box) draw no halo.
    bool cutFaceHalos = false;
    bool operator==(const Clipping&) const = default;
    bool cropped() const { return cropLo != glm::dvec3(0) || cropHi != glm::dvec3(1); }
};

/// How one label shows: hidden or faded (its opacity multiplies the transfer function's), or
/// recoloured (its colour replaces the transfer function's). Matched to the map's labels like
/// LabelWeight: by name, else by value.
/// The LabelStyle name that styles every label but the background (named styles override it).
inline constexpr const char* kAllLabels = "*";

struct LabelStyle {
    std::string name;
    int value = -1;
    bool visible = true;
    double opacity = 1;         ///< while visible: multiplies the transfer function's opacity
    /// While visible: the label is at least this opaque whatever the transfer function (a
    /// structure of low-contrast tissue shown as a solid).
    double solid = 0;
    double shown() const { return visible ? opacity : 0.0; }
    bool recolor = false;
    glm::dvec3 color{1, 1, 1};  ///< used when recolor is set
    bool operator==(const LabelStyle&) const = default;
};

/// A segmentation beside the scan (LabelMap.h): where it is, and how its labels show.
struct LabelSettings {
    /// The label map file; empty: none. Absolute, or relative to the scene file's folder.
    std::string path;
    /// Colour tables / name lists; empty: those found beside the label file.
    std::vector<std::string> tables;
    /// How much every label takes its table colour over the transfer function's (0 none, 1 all).
    double tint = 0;
    std::vector<LabelStyle> styles;  ///< labels that differ from the default (visible, untinted)
    bool operator==(const LabelSettings&) const = default;
    bool any() const { return !path.empty(); }
};

/// Where a figure's scale bar sits: in the corner that holds the least of the figure (Auto), or
/// in a given one.
enum class FigureCorner { Auto, BottomLeft, BottomRight, TopLeft, TopRight };
/// "auto", "bottom-left", "bottom-right", "top-left", "top-right".
const char* figureCornerName(FigureCorner c);
/// The corner a name gives (as figureCornerName writes it); false when it names none.
bool parseFigureCorner(const std::string& name, FigureCorner& out);

/// A callout: a structure's name beside the figure with a leader line to a point of its surface.
struct Callout {
    std::string name;    ///< the label's name (as the label map's table gives it)
    int value = 0;       ///< the label's value in the map (0: find it by name)
    /// Where the leader line ends: a 3D point (world mm) on the structure's visible surface, so a
    /// small camera change keeps it on the structure. Unset until placed (found from the view).
    bool anchored = false;
    glm::dvec3 anchor{0, 0, 0};
    bool operator==(const Callout&) const = default;
};

/// What is drawn over the figure for print (Annotations.h): a scale bar, the patient directions
/// at the figure's edges, callouts. In exports they are flattened into the figure, or a layer of
/// their own ("Annotations") in a layered export (scene version 13).
struct Annotations {
    double scaleBarMm = 0;            ///< length of the scale bar in mm; 0: none
    FigureCorner scaleBarCorner = FigureCorner::Auto;
    bool orientationLetters = false;  ///< patient directions at the edges (only when known)
    std::vector<Callout> callouts;
    bool any() const { return scaleBarMm > 0 || orientationLetters || !callouts.empty(); }
    bool operator==(const Annotations&) const = default;
};

/// A transfer function the user imported from another tool (TransferFunctionIO.h) and the
/// shading it came with. A halo template keeps both: it never sets the transfer function, and it
/// sets shading on or off only where it declares so (HaloPreset::hasShading: cartoon), else it
/// returns to the import's, not to the default (applyPreset; scene version 16).
struct TransferFunctionImport {
    std::string name;  ///< the preset's name; empty: the transfer function was not imported
    std::string file;  ///< the name of the file it came from (for messages)
    /// The preset's shading on or off; none where its format has none (ParaView's maps).
    std::optional<bool> shading;
    bool any() const { return !name.empty(); }
    bool operator==(const TransferFunctionImport&) const = default;
};

struct Scene {
    VolumeSource volume;
    LabelSettings labels;
    Annotations annotations;
    Clipping clipping;
    ColorRamp transferFunction;
    /// Where the transfer function came from when imported; cleared when it is replaced by one of
    /// ours (the default for a new scan, a CT window), kept through edits of its points.
    TransferFunctionImport transferFunctionImport;
    Camera camera;
    RenderSettings render;
    int width = 512;
    int height = 512;
    std::vector<HaloParams> halos;  ///< at most kMaxHalos; channel j is halos[j]
    HaloSharedSettings haloSettings;
    bool operator==(const Scene&) const = default;

    /// Number of halos that are enabled and can contribute.
    int activeHaloCount() const;
};

/// Parses an orientation code ("LPS", "RAI", ...: each of the three patient axes once) into the
/// direction matrix whose columns are the index axes in LPS; false when it is not one.
bool parseOrientation(const std::string& code, glm::dmat3& out);
/// The axes the scene displays its volume with: the scene's orientation when it sets one, else
/// the volume's own (Volume::displayAxes). Every renderer, the picking and the framing use it.
glm::dmat3 sceneAxes(const Scene& s, const Volume& v);
/// Whether the patient directions of sceneAxes are known: the scene sets an orientation (the
/// user's, e.g. `--orient` or Set orientation), or the volume's file states one.
bool sceneOrientationKnown(const Scene& s, const Volume& v);
/// The orientation code (index axes i, j, k -> patient L/R, P/A, S/I, as parseOrientation reads
/// it) of a volume shown with `currentAxes` (sceneAxes), from two of its six standard views as
/// they look now: the one that shows the face (`front`) and the one that shows the top of the
/// head (`top`). With it the anterior view shows the face, superior up. Two external views cannot
/// tell left from right (a head is nearly symmetric): the remaining index axis keeps the side it
/// is shown towards now when that is left or right (so LPS's i stays L: the image columns run as
/// the file stores them), else the handedness of `currentAxes`; Flip left–right changes it.
/// nullopt when both views look along the same axis (the same view, or opposite ones).
std::optional<std::string> orientationFromViews(const glm::dmat3& currentAxes, StandardView front, StandardView top);

/// A default transfer function for a volume: skin translucent, bone opaque. A CT whose values
/// are Hounsfield units (modality CT, air near -1000 HU) gets one set in HU (holdsHounsfieldUnits);
/// an MR (looksLikeMr) its surface against the background (Otsu's threshold) opaque; other scans
/// one from their histogram (air and background transparent).
ColorRamp defaultTransferFunction(const Volume& v);
/// Whether a volume's values are Hounsfield units: modality CT and a minimum at or below -500.
bool holdsHounsfieldUnits(const Volume& v);
/// Whether a volume is taken as an MR for its default transfer function: modality MR, or no
/// modality, no negative values and a NIfTI or Analyze file.
bool looksLikeMr(const Volume& v);
/// A scene framing the volume with the default transfer function and no halos.
Scene defaultScene(const Volume& v);

/// Data-derived gradient scale for halo seeding: 1 / (a high quantile of the voxel gradient
/// magnitude in normalised value per voxel), so that alpha = 32 soft-thresholds the strong edges
/// (skin, bone) and not the noise of soft tissue. Deterministic; subsamples large volumes.
double autoGradientScale(const Volume& v);

/// The automatic gradient smoothing sigma (mm) for a volume's spacing (docs/halo-pipeline.md,
/// "Smoothed gradients").
double autoGradientSmoothing(const Volume& v);
/// The reconstruction a frame of `rs` uses (Auto is linear: the view's).
bool cubicSlices(const RenderSettings& rs);
bool smoothReconstruction(const RenderSettings& rs);
/// The index axis Catmull-Rom runs along: the one of the largest spacing (k on ties).
int cubicSliceAxis(const Volume& v);
/// Auto's threshold for scans without thick slices: smooth where a voxel spans at least this many
/// pixels of the figure. Trilinear's creases draw rings where a surface faces the viewer once a
/// voxel spans a few pixels: the MRI's forehead at 2048² (6.1 pixels a voxel) shows them, its
/// 512² (1.5) does not, and at 1.5 the B-spline's half-voxel smoothing would show instead.
constexpr double kSmoothVoxelPixels = 3.0;
/// How many pixels of a figure `width` x `height` the volume's finest voxel spacing spans (at the
/// target's depth for a perspective camera).
double voxelPixels(const Camera& c, const Volume& v, int width, int height);
/// For an export: Auto becomes smooth where the spacing along cubicSliceAxis is at least
/// kCubicSlicesAnisotropy times the larger of the other two, or where a voxel spans at least
/// kSmoothVoxelPixels pixels (`voxelPx`, voxelPixels; 0: not known), else linear; an explicit
/// choice stays.
Reconstruction resolveExportReconstruction(Reconstruction r, const Volume& v, double voxelPx = 0);
/// The most an export supersamples: 2 on each axis, 4x the pixels (a 511^2 figure renders at
/// 1022^2, a quarter of a 2048^2 frame's memory; 3x measured better on the demo's lines but costs
/// 9x the pixels).
constexpr int kMaxExportSupersample = 2;
/// For an export of `width` x `height` (issue 35): how many times larger on each axis to render
/// and box-downsample. 2 where the scene has halos with widths set at a reference size
/// (haloSettings.referenceSize > 0) and the figure's shorter side is below it: the halo field then
/// lives at or above the reference size, and the thin lines of the sharp profiles, masks and
/// contours are evaluated finer and averaged, as in a large export; else 1 (a scene without
/// halos has no such lines, and at or above the reference size the field is already reduced).
/// Halos switched off count: the figure's twin without halos (the studio's switch) then renders
/// its volume alike, its silhouettes' anti-aliasing the same; a scene with none (halo-render
/// --no-halos, a sheet's noHalos panel) is 1x. Not for the live view or previews (latency) nor
/// tiled figures (beyond a tile, 4096).
int exportSupersample(const Scene& scene, int width, int height);
const char* reconstructionName(Reconstruction r);
/// "auto", "linear", "cubic-slices" or "smooth"; false for anything else.
bool parseReconstruction(const std::string& s, Reconstruction& r);
/// The gradient smoothing sigma of `rs` along the volume's index axes, in voxels (0: none).
glm::dvec3 gradientSmoothingSigma(const RenderSettings& rs, const Volume& v);

} // namespace halo
