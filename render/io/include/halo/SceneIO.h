#pragma once
// Versioned JSON scene and halo preset files. Reading validates everything before anything is
// returned: a file that fails leaves the caller's scene untouched.
#include <string>
#include <vector>

#include "halo/ReadReport.h"
#include "halo/Scene.h"

namespace halo {

constexpr const char* kSceneFormat = "halo-studio-scene";
constexpr const char* kPresetFormat = "halo-studio-halo-preset";
/// What each version added; a file of an older version is upgraded one version at a time
/// (SceneMigrations.h, one step a version) before it is read, so the reader knows only the current one.
/// Version 1: volume, transfer function, camera, render settings, output size.
/// Version 2: adds "halos" and "haloSettings". Version 1 files load with no halos.
/// Version 3: halo widths are relative to the image (haloSettings.referenceSize, default 512);
/// a version 2 file without "referenceSize" gets its saved output size, so it keeps its look.
/// Version 4: adds "labels" (a label map, its tables, tint and label styles) and per halo
/// "labelInfluence"; older files have neither and read as before.
/// Version 5: render.gradientSmoothing ("auto" or a sigma in mm; older files read as "auto") and
/// volume.series (the DICOM series picked from a folder or patient CD, by SeriesInstanceUID).
/// Version 6: per halo "depthFade" (DepthFade: near, far, farStrength, farColor, colorAmount);
/// older files have none.
/// Version 7: up to 16 halos (kMaxHalos, run in groups of four); older files, written with at
/// most four, read as before (a file of an older version with more is refused).
/// Version 8: volume.colorScalar and render.volumeColors (colour volumes).
/// Version 9: render.seedCrossings (seeds at the contour crossings between slices; on). Older
/// files read with it on, and their seedSubsteps of 3, the default then, as 1: the crossings
/// find the contours those extra seed samples were for, at a third of their cost.
/// Version 10: render.surfaceSubsamples (sub-samples of the surface segments; 1, none, when
/// absent, as older files were rendered).
/// Version 11: render.surfaceSubsamples 4 by default (a file of version 11 without it reads 4;
/// older files without it still 1, so they keep their look).
/// Version 12: a halo's "alpha" (the exponent on the gradient magnitude) is 1 when absent, was
/// 0.125 (HaloParams::alpha); older files without it still read 0.125.
/// Version 13: "annotations" (scale bar, orientation letters, callouts; Annotations in Scene.h).
/// Version 14: volume.downsample (a file's volume loaded downsampled, 1 to 16; older files read 1).
/// Version 15: render.reconstruction ("auto", "linear" or "cubic-slices"); older files read as
/// "linear", as they were rendered.
/// Version 16: transferFunction.imported (the preset's name, its file and its shading, when the
/// transfer function was imported from Slicer or ParaView: TransferFunctionImport); older files
/// have none.
/// Version 17: haloSettings.generations (generations over the depth the slices span; 128 by
/// default); older files read 0, a generation every M slices, as they were rendered.
/// Version 18: render.reconstruction "smooth" (the cubic B-spline along every axis), what auto
/// exports of thick slices now resolve to; nothing else changes, older files read as they were.
constexpr int kSceneVersion = 18;
/// Preset version 2: the same for presets; a version 1 preset was made at the default size.
/// Preset version 3: label influences and label styles, by label name (an atlas's names).
/// Preset version 4: per halo "depthFade".
/// Preset version 5: up to 16 halos, as scene version 7.
/// Preset version 6: "alpha" 1 when absent, as scene version 12.
/// Preset version 7: haloSettings.generations, as scene version 16 (older presets read 0).
constexpr int kPresetVersion = 7;

/// Parses a scene from JSON text. `origin` names the file in messages; `baseDir` resolves a
/// relative volume path. Throws InputError naming origin and the JSON path of the bad field.
Scene sceneFromJson(const std::string& text, const std::string& origin,
                    const std::string& baseDir = "", ReadReport* report = nullptr);
/// Reads a scene file. Throws InputError if it cannot be read or does not validate.
Scene readSceneFile(const std::string& path, ReadReport* report = nullptr);
/// Serialises a scene at the current version. A relative volume path is written relative to
/// `baseDir` when given.
std::string sceneToJson(const Scene& s, const std::string& baseDir = "");
/// Writes atomically (temporary file in the same folder, then rename). Throws InputError.
void writeSceneFile(const std::string& path, const Scene& s);

/// A halo preset: one to kMaxHalos halos and the shared halo settings, without volume or camera.
struct HaloPreset {
    std::string name;
    std::string description;
    std::vector<HaloParams> halos;
    HaloSharedSettings settings;
    /// Optional render overrides some styles need (the cartoon style turns shading off).
    bool hasShading = false;
    bool shading = true;
    /// Label styles and tint (no files) for a case segmented with the same atlas.
    bool hasLabelStyles = false;
    LabelSettings labelStyles;
};

HaloPreset presetFromJson(const std::string& text, const std::string& origin,
                          ReadReport* report = nullptr);
HaloPreset readPresetFile(const std::string& path, ReadReport* report = nullptr);
std::string presetToJson(const HaloPreset& p);
void writePresetFile(const std::string& path, const HaloPreset& p);
/// Replaces the scene's halos and halo settings with the preset's, and the shading and the label
/// styles and tint with the preset's or, when it has none, the defaults (shading on, no label
/// styles): applying A then B gives what B gives on its own. A scene whose transfer function was
/// imported (Scene::transferFunctionImport) keeps it, as every scene does (no template carries
/// one), and returns to the import's shading where the preset declares none: there too A then B
/// gives what B gives on the same imported scene.
void applyPreset(Scene& s, const HaloPreset& p);
/// What applyPreset(s, p) keeps of an imported transfer function, as a clause for a status line
/// ("kept the imported transfer function 'CT-Bone' (presets.xml) and its shading (off)"; "...;
/// shading off, as the template sets it"); empty when the scene's was not imported.
std::string keptByTemplate(const Scene& s, const HaloPreset& p);

/// Built-in templates (resources/presets), by name.
std::vector<std::string> builtinPresetNames();
/// Throws InputError listing the known names when `name` is not one.
HaloPreset builtinPreset(const std::string& name);
/// A preset given as a file (a path with a '/' or a .json name) or as a built-in template's name.
HaloPreset loadPreset(const std::string& nameOrFile);
/// Whether the JSON file at `path` is a halo preset (its "format" says so), not a scene. False
/// when it cannot be read: whoever opens it reports why.
bool isPresetFile(const std::string& path);

/// Built-in scenes (resources/scenes), by name ("demo" is the demo figure).
std::vector<std::string> builtinSceneNames();
/// Throws InputError listing the known names. `report` tells what the scene left to the volume.
Scene builtinScene(const std::string& name, ReadReport* report = nullptr);

/// Writes `text` to `path` atomically. Throws InputError naming the path.
void writeFileAtomic(const std::string& path, const std::string& text);
/// Reads a whole file. Throws InputError naming the path.
std::string readTextFile(const std::string& path, std::size_t maxBytes = 64u << 20);

} // namespace halo
