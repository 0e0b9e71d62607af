#pragma once
// Each halo and render parameter declared once: its JSON key, the range a scene file may hold
// (which the frame plan clamps to as well), its default, unit, label and tooltip, and the span
// its widget drags over. The scene reader (SceneIO.cpp), the studio's panels (widgets/), the plan
// (FramePlan.cpp, FrameSetup.cpp), the structs' defaults (Halo.h, Scene.h) and the parameter list
// in docs/parameters.md (`halo-render --list-parameters`, kept equal by a test) all read it, so a
// range or a default changed here changes everywhere.
#include <algorithm>
#include <span>
#include <string>

namespace halo {

enum class ParamKind { Number, Integer, Boolean, Choice, Vector };

struct Param {
    /// The object that holds the key, as a JSON path from the file's root ("halos[]" for each
    /// halo), and the key in it.
    const char* object;
    const char* key;
    ParamKind kind = ParamKind::Number;
    /// What a file may hold (the reader refuses the rest, naming file and field); the plan clamps
    /// to it. openLo: lo itself is refused.
    double lo = 0, hi = 1;
    bool openLo = false;
    double def = 0;
    const char* unit = "";
    /// The widget's label (as the panels show it) and tooltip (also the docs' description).
    const char* label = "";
    const char* tooltip = "";
    /// The span a widget drags over, within [lo, hi] (a file may hold more), in the widget's
    /// units (the value times uiScale: percent for fractions shown as such); its decimals.
    double uiLo = 0, uiHi = 1;
    double uiScale = 1;
    int decimals = 0;
    /// Docs: the default when it is not a number ("auto"), and a choice's words.
    const char* defaultText = nullptr;
    const char* choices = nullptr;

    constexpr double clamp(double v) const { return std::clamp(v, lo, hi); }
    constexpr int clamp(int v) const { return std::clamp(v, int(lo), int(hi)); }
    std::string path() const { return std::string(object) + "." + key; }
};

namespace param {

// Per halo (HaloParams, Halo.h).
inline constexpr Param kType{.object = "halos[]", .key = "type", .kind = ParamKind::Choice, .label = "Type",
    .tooltip = "Emissive halos glow or outline in their profile's colour; occlusive ones darken what lies behind",
    .defaultText = "emissive", .choices = "emissive, occlusive"};
inline constexpr Param kSpread{.object = "halos[]", .key = "spread", .lo = 0, .hi = 1, .def = 0.85,
    .label = "spread d",
    .tooltip = "How far the halo spreads (d): each spreading pass carries d of the spread field on; 0 keeps the edge unspread",
    .uiLo = 0, .uiHi = 1, .decimals = 3};
inline constexpr Param kAlpha{.object = "halos[]", .key = "alpha", .lo = 0, .hi = 1e4, .def = 1,
    .label = "α (gradient)",
    .tooltip = "Exponent on the scaled gradient magnitude: larger seeds only the strongest edges",
    .uiLo = 0, .uiHi = 256, .decimals = 3};
inline constexpr Param kBeta{.object = "halos[]", .key = "beta", .lo = 0, .hi = 1e4, .def = 32,
    .label = "β (contour)",
    .tooltip = "Exponent on the contour term (1 - |n·v|): larger seeds only where a surface turns away from the view",
    .uiLo = 0, .uiHi = 256, .decimals = 3};
inline constexpr Param kGradientScale{.object = "halos[]", .key = "gradientScale", .lo = 0, .hi = 1e6,
    .openLo = true, .def = 0, .label = "gradient scale",
    .tooltip = "Multiplies |∇f| before the exponent α; 0 (auto) derives it from the data",
    .uiLo = 0, .uiHi = 1000, .decimals = 2, .defaultText = "\"auto\""};
inline constexpr Param kOpacityScale{.object = "halos[]", .key = "opacityScale", .lo = 0, .hi = 100, .def = 1,
    .label = "opacity scale", .tooltip = "Multiplies the opacity of the halo's profile; 0 hides the halo",
    .uiLo = 0, .uiHi = 4, .decimals = 3};
inline constexpr Param kFocusPoint{.object = "halos[].focus", .key = "point", .kind = ParamKind::Vector,
    .lo = -1e6, .hi = 1e6, .def = 0, .unit = "mm", .label = "Point",
    .tooltip = "Centre of the focus region (world mm)", .uiLo = -2000, .uiHi = 2000, .decimals = 1,
    .defaultText = "[0, 0, 0]"};
inline constexpr Param kFocusRadius{.object = "halos[].focus", .key = "radius", .lo = 0, .hi = 1e6, .def = 30,
    .unit = "mm", .label = "radius", .tooltip = "Inside this distance of the focus point the halo is whole",
    .uiLo = 0, .uiHi = 2000, .decimals = 1};
inline constexpr Param kFocusTransition{.object = "halos[].focus", .key = "transition", .lo = 0, .hi = 1e6,
    .def = 10, .unit = "mm", .label = "transition",
    .tooltip = "Distance beyond the radius over which the halo fades out; 0 is a hard edge",
    .uiLo = 0, .uiHi = 2000, .decimals = 1};
inline constexpr Param kDirectionCenter{.object = "halos[].directionalInfluence[]", .key = "center",
    .lo = -720, .hi = 720, .def = 0, .unit = "°", .label = "centre",
    .tooltip = "Image-plane direction of the range of seeding directions", .uiLo = 0, .uiHi = 360, .decimals = 1};
inline constexpr Param kDirectionWidth{.object = "halos[].directionalInfluence[]", .key = "width", .lo = 0,
    .hi = 360, .def = 90, .unit = "°", .label = "width", .tooltip = "Width of the range of directions",
    .uiLo = 0, .uiHi = 360, .decimals = 1};
inline constexpr Param kDirectionSoftness{.object = "halos[].directionalInfluence[]", .key = "softness",
    .lo = 0, .hi = 360, .def = 30, .unit = "°", .label = "softness",
    .tooltip = "Angle over which the range fades out at each side", .uiLo = 0, .uiHi = 180, .decimals = 1};
inline constexpr Param kFadeNear{.object = "halos[].depthFade", .key = "near", .lo = 0, .hi = 1, .def = 0.25,
    .unit = "of the depth", .label = "near depth",
    .tooltip = "In front of this depth (percent of the volume's depth along the view) the halo is whole.",
    .uiLo = 0, .uiHi = 100, .uiScale = 100};
inline constexpr Param kFadeFar{.object = "halos[].depthFade", .key = "far", .lo = 0, .hi = 1, .def = 0.9,
    .unit = "of the depth", .label = "far depth",
    .tooltip = "Behind this depth the halo keeps only the strength at far.", .uiLo = 0, .uiHi = 100,
    .uiScale = 100};
inline constexpr Param kFadeFarStrength{.object = "halos[].depthFade", .key = "farStrength", .lo = 0, .hi = 1,
    .def = 0.25, .label = "strength at far", .tooltip = "The halo's strength behind the far depth.",
    .uiLo = 0, .uiHi = 100, .uiScale = 100};
inline constexpr Param kFadeColorAmount{.object = "halos[].depthFade", .key = "colorAmount", .lo = 0, .hi = 1,
    .def = 0, .label = "far colour amount",
    .tooltip = "How far an emissive halo's colour moves towards the far colour at the far depth.",
    .uiLo = 0, .uiHi = 100, .uiScale = 100};

// Shared by the halos of a scene (HaloSharedSettings, Halo.h).
inline constexpr Param kSlicesPerGeneration{.object = "haloSettings", .key = "M", .kind = ParamKind::Integer,
    .lo = 1, .hi = 100000, .def = 4, .unit = "slices", .label = "M (slices per generation)",
    .tooltip = "Slices composited between two halo generations: fewer is closer to the converged halos, slower",
    .uiLo = 1, .uiHi = 64};
// The cadence scenes use by default: M follows the depth the slices span, at least the scene's M
// (FramePlan.cpp, slicesPerGeneration), 128 = M 4 at Δs 0.5 on a volume 256 voxels deep (the
// issue's example; every template and the demo scene state it). 96 was tried (2026-12-24: the
// 384^3 demo then runs as many generations as the 192^3 one): its share of the reference moved
// within the machine's noise, and a default change would change how files without the key load.
inline constexpr Param kGenerations{.object = "haloSettings", .key = "generations", .kind = ParamKind::Integer,
    .lo = 0, .hi = 100000, .def = 128, .unit = "over the depth", .label = "generations over the depth",
    .tooltip = "At most this many halo generations over the depth the slices span, and never more often than every M "
               "slices: finer slices or a larger volume add no generations. 0: one generation every M slices",
    .uiLo = 0, .uiHi = 512};
inline constexpr Param kSpreadingPasses{.object = "haloSettings", .key = "N", .kind = ParamKind::Integer,
    .lo = 0, .hi = 12, .def = 4, .unit = "passes", .label = "N (spreading passes)",
    .tooltip = "Spreading passes of each generation: the halos reach about 2^N - 1 pixels at the reference size",
    .uiLo = 0, .uiHi = 12};
inline constexpr Param kDepthWindow{.object = "haloSettings", .key = "depthWindow", .lo = 0, .hi = 1000,
    .def = 4, .unit = "voxels", .label = "depth window",
    .tooltip = "Depth a seeding structure must end by before its halo shows; 0 applies each field at once",
    .uiLo = 0, .uiHi = 64, .decimals = 1};
inline constexpr Param kResolution{.object = "haloSettings", .key = "resolution", .kind = ParamKind::Choice,
    .label = "halo resolution",
    .tooltip = "Generate the halo field at half the frame's resolution: about a quarter of the generation cost",
    .defaultText = "full", .choices = "full, half"};
inline constexpr Param kReferenceSize{.object = "haloSettings", .key = "referenceSize", .kind = ParamKind::Integer,
    .lo = 0, .hi = 65536, .def = 512, .unit = "px", .label = "halo widths set at (px)",
    .tooltip = "The image size (shorter side, pixels) at which N passes give the halo widths. Larger and "
               "smaller images scale them, so the view, the preview while dragging and a figure "
               "exported at any size look alike. 0: widths in pixels of each image.",
    .uiLo = 0, .uiHi = 16384};

// Render settings (RenderSettings, Scene.h).
inline constexpr Param kSampleDistance{.object = "render", .key = "sampleDistance", .lo = 0.01, .hi = 16,
    .def = 0.5, .unit = "voxels", .label = "Δs (voxels)",
    .tooltip = "Distance between slices: smaller is closer to the converged image, slower",
    .uiLo = 0.05, .uiHi = 8, .decimals = 3};
inline constexpr Param kShading{.object = "render", .key = "shading", .kind = ParamKind::Boolean, .def = 1,
    .label = "Shading", .tooltip = "Phong shading of the volume with the gradient as the normal"};
inline constexpr Param kAmbient{.object = "render.lighting", .key = "ambient", .lo = 0, .hi = 10, .def = 0.25,
    .label = "ambient", .tooltip = "Ambient light", .uiLo = 0, .uiHi = 1, .decimals = 2};
inline constexpr Param kDiffuse{.object = "render.lighting", .key = "diffuse", .lo = 0, .hi = 10, .def = 0.7,
    .label = "diffuse", .tooltip = "Diffuse light", .uiLo = 0, .uiHi = 1, .decimals = 2};
inline constexpr Param kSpecular{.object = "render.lighting", .key = "specular", .lo = 0, .hi = 10, .def = 0.3,
    .label = "specular", .tooltip = "Specular light", .uiLo = 0, .uiHi = 1, .decimals = 2};
inline constexpr Param kShininess{.object = "render.lighting", .key = "shininess", .lo = 0, .hi = 1e4, .def = 32,
    .label = "shininess", .tooltip = "Phong exponent of the specular light", .uiLo = 1, .uiHi = 256};
inline constexpr Param kTransparentBackground{.object = "render", .key = "transparentBackground",
    .kind = ParamKind::Boolean, .def = 0, .label = "Transparent background (export)",
    .tooltip = "Exported figures keep alpha instead of the background colour"};
inline constexpr Param kEarlyTermination{.object = "render", .key = "earlyTermination", .lo = 0.5, .hi = 1,
    .def = 0.995, .label = "early termination",
    .tooltip = "Opacity at which a ray's colour stops (with halos its seeds go on, and a tile of rays, with all tiles "
               "within the halos' reach, is drawn no more)",
    .uiLo = 0.5, .uiHi = 1, .decimals = 3};
inline constexpr Param kPrecomputedGradients{.object = "render", .key = "precomputedGradients",
    .kind = ParamKind::Boolean, .def = 1, .label = "precomputed gradients",
    .tooltip = "Gradients from a texture computed once, not from six samples at every step"};
inline constexpr Param kSeedSubsteps{.object = "render", .key = "seedSubsteps", .kind = ParamKind::Integer,
    .lo = 1, .hi = 8, .def = 1, .label = "seed samples per slice",
    .tooltip = "More seed samples between slices find thin contours without a smaller sample distance",
    .uiLo = 1, .uiHi = 8};
inline constexpr Param kSeedCrossings{.object = "render", .key = "seedCrossings", .kind = ParamKind::Boolean,
    .def = 1, .label = "Seeds at contour crossings",
    .tooltip = "Seed where a surface turns away from the view between two slices, so contour halos "
               "stay unbroken at the default sample distance"};
inline constexpr Param kSurfaceSubsamples{.object = "render", .key = "surfaceSubsamples",
    .kind = ParamKind::Integer, .lo = 1, .hi = 8, .def = 4, .label = "surface sub-samples",
    .tooltip = "Where a sample is opaque, shade the segment before it at this many points: no rings "
               "where a surface faces the viewer in large figures (1: off; slower)",
    .uiLo = 1, .uiHi = 8};
inline constexpr Param kProfileFilter{.object = "render", .key = "profileFilter", .kind = ParamKind::Boolean,
    .def = 1, .label = "Anti-aliased halo profiles",
    .tooltip = "Filter each halo's profile over what its field spans within a pixel, so sharp "
               "borders draw smooth lines"};
inline constexpr Param kVolumeColors{.object = "render", .key = "volumeColors", .kind = ParamKind::Boolean,
    .def = 1, .label = "The volume's own colours",
    .tooltip = "A colour volume (cryosection photographs, secondary captures) shows its own colours; "
               "the transfer function gives the opacity. Unticked, the transfer function colours it."};
inline constexpr Param kReconstruction{.object = "render", .key = "reconstruction", .kind = ParamKind::Choice,
    .label = "Reconstruction",
    .tooltip = "How values are read between voxels. Cubic (Catmull-Rom) along the slice axis "
               "draws bone smoothly where the slices are thick, without the terraces of linear, "
               "at about 2 to 3 times the frame time. Smooth (cubic B-spline along every axis) "
               "also removes the thin lines Catmull-Rom leaves at the slice spacing and the rings "
               "between voxels where a surface faces the viewer; it softens by about half a voxel. "
               "Auto: linear in the view, smooth for exports where the slice spacing is at least "
               "1.3 times the pixel spacing.",
    .defaultText = "auto", .choices = "auto, linear, cubic-slices, smooth"};
inline constexpr Param kGradientSmoothing{.object = "render", .key = "gradientSmoothing", .lo = 0, .hi = 16,
    .def = -1, .unit = "mm", .label = "gradient smoothing σ (mm)",
    .tooltip = "Sigma of the Gaussian the shading and seeding gradients are taken from; 0: none, "
               "\"auto\": chosen from the voxel spacing",
    .uiLo = 0, .uiHi = 16, .decimals = 2, .defaultText = "\"auto\""};

} // namespace param

/// Every parameter above, in the order of docs/parameters.md.
std::span<const Param* const> allParams();
/// docs/parameters.md's list, as `halo-render --list-parameters` prints it.
std::string parametersMarkdown();

} // namespace halo
