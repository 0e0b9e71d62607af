#include "CliOptions.h"

#include "halo/Error.h"
#include "halo/Image.h"
#include "halo/Layers.h"
#include "halo/TurntableRender.h"
#include "halo/VolumeIO.h"

#include "CliAnimation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <tuple>

namespace cli {

namespace {

const char* kHelp = R"(halo-render: render a volume with flexible volumetric halos, headless.

Usage:
  halo-render [--scene FILE] [--volume FILE] [--preset FILE|NAME] [--size WxH] --out FILE
  halo-render --sheet SHEET [--scene FILE] [--volume FILE] [--preset P] --out FILE
  halo-render --list-presets
  halo-render --info FILE
  halo-render --list-series PATH

Options:
  --scene FILE      scene file (JSON, format "halo-studio-scene"); default: the built-in demo
                    scene (resources/scenes/demo.json: the phantom with three halos)
  --volume FILE     volume to render (replaces the scene's); a file or a DICOM/TIFF folder
  --preset P        halo preset file, or the name of a built-in template (see --list-presets)
  --tf-import FILE  transfer function from 3D Slicer (presets.xml, .vp, .vp.json) or ParaView
                    (colour map .json), in the scan's units, with its shading terms; it stays
                    over the scene's and a --preset's (docs/transfer-functions.md)
  --tf-preset NAME  the preset to take from a --tf-import file that holds several
  --size WxH        output size in pixels (default: the scene's, 512x512)
  --out FILE        image to write: .png, .tif, .exr or .jpg (by extension)
  --bits 8|16       bits per channel for PNG and TIFF (default 8)
  --transparent     transparent background, alpha kept (not for JPEG)
  --width-mm MM     print width: the figure gets round(MM / 25.4 * dpi) pixels across; the
                    height follows the aspect of --size (or the scene's size) unless given
  --height-mm MM    print height, likewise (1 to 5000 mm each)
  --width-in IN, --height-in IN  the same in inches
  --dpi D           print resolution, 1 to 10000 dots per inch (default 300 with a print size),
                    written into the file (PNG pHYs, TIFF/JPEG resolution, EXR attribute);
                    alone it keeps the pixel size of --size or the scene
  --cmyk PROFILE    separate the figure to CMYK with this ICC output profile (perceptual, black
                    point compensation) and embed it; --out must be a .tif. A transparent
                    figure is flattened over its background (a warning says so). Without
                    --cmyk, PNG, TIFF and JPEG files carry the sRGB profile
  --view NAME       anterior, posterior, left, right, superior or inferior
  --orient CODE     where the volume's index axes i, j, k point, when the file says nothing or
                    the wrong thing: three letters of L/R, P/A, S/I (e.g. LPI: slices head to toe)
  --downsample N    load the volume downsampled by N per axis (1 to 16; box filter), for speed
                    or a small GPU; the scene records it (volume.downsample)
  --color-scalar C  colour volumes: opacity and halo seeds from luminance (default), red,
                    green or blue
  --no-volume-colors  colour volumes: colour them by the transfer function, not their own colours
  --seed-substeps N seed samples per slice (default: the scene's, 1)
  --surface-subsamples N  sub-samples of each surface segment (1-8; default: the scene's, 4 for a new one):
                    no rings where a surface faces the viewer in large figures, at a cost
  --reconstruction R  auto, linear, cubic-slices or smooth: values and gradients between voxels
                    trilinear, Catmull-Rom along the slice axis (no terraces on bone from
                    thick slices), or smooth: the cubic B-spline along every axis (neither
                    thin lines at the slice spacing nor rings between voxels; default: the
                    scene's, auto: smooth where the slice spacing is at least 1.3 times the
                    in-plane spacing)
  --no-seed-crossings  seeds at the slice samples only, not at the contour crossings between them
  --perspective     perspective projection (default: the scene's, orthographic)
  --sample-distance DS  sample distance in voxels (default: the scene's, 0.5)
  --gradient-smoothing S  sigma (mm) of the Gaussian the shading and seeding gradients are
                    taken from, 0 for none, or auto (default: the scene's, auto: from the
                    voxel spacing, so thick slices show no terraces)
  --M M             a halo generation every M slices (default: the scene's or the preset's
                    cadence, 128 generations over the depth)
  --generations G   G halo generations over the depth the slices span (M follows it)
  --crop X0,Y0,Z0,X1,Y1,Z1  keep only this part of the volume's box (fractions along i, j, k)
  --cut-face-halos  let what the box, the crop box and the planes cut seed halos along the cut
                    (by default seeds fade out towards every cut)
  --clip-plane PX,PY,PZ,NX,NY,NZ  cut away the half-space the normal points into (world mm,
                    box centred at the origin; x patient left, y posterior, z superior); up to 6
  --no-halos        render without halos (the reference renderer)
  --context KIND    osmesa (default, CPU) or egl (GPU through EGL, no display needed)
  --cpu-reference   render with the double-precision CPU reference instead of OpenGL
  --layers          write the figure as layers for a paint program: background, volume, one
                    layer a halo (normal blend, together the flat figure); .tif pages or .exr parts
  --turntable N     an animation of N frames turning the camera about an axis through its
                    target, each frame as the still of its pose; --out is an .mp4 (H.264) or
                    a frame pattern such as frames/ct_%04d.png (each frame keeps its scene)
  --turntable-axis A  up (the view's up, default), or S, I, L, R, P, A
  --turntable-degrees D  the whole turn (default 360)
  --fps F           frames per second of the video (default 24)
  --sweep H:P:FROM:TO  with an animation: sweep halo H's (1 = the first) parameter P linearly
                    from FROM at the first frame to TO at the last; P is opacity, spread,
                    focusRadius (mm) or focusPoint (x,y,z world mm); repeatable
  --animation FILE  an animation file (halo-studio-animation: frames, fps, turn, sweeps and
                    camera keyframes interpolated between them, docs/animation.md)
  --tile PX         longest side of a render tile (default 4096): larger figures render in
                    tiles with a margin for the halos' reach and stream to the file
  --reference-size PX  image size (shorter side) at which halo widths are defined (default:
                    the scene's, 512); 0: widths in pixels of each image
  --supersample K   auto (default), 1 or 2: render at K times the size and box-downsample;
                    auto is 2 for a scene with halos (on or off) whose shorter side is below
                    the reference size (smooth halo lines), else 1 (so --no-halos is 1);
                    sheets use auto, figures beyond one tile are not supersampled
  --labels FILE     a label map on the volume's grid (NIfTI, NRRD, Slicer .seg.nrrd, MetaImage),
                    or a DICOM SEG of the volume (placed on its grid): halos can be limited to
                    labels, labels hidden or recoloured (docs/labels.md)
  --label-table FILE  label names/colours (MRIcron .lut, ITK-SNAP .txt, FreeSurfer LUT, or
                    'value name' lines); repeatable; default: the ones beside the label file
  --label-tint T    0..1: how much every label shows its table colour
  --label-info FILE print a label map's labels (value, name, colour, voxels); a DICOM SEG
                    on its own grid
  --scale-bar MM    a scale bar of MM millimetres in a corner of the figure that holds none of it
                    (exact for an orthographic camera; a perspective one: at the target's depth)
  --scale-bar-corner C  auto (default), bottom-left, bottom-right, top-left or top-right
  --orientation-letters  the patient directions (L/R, A/P, S/I) at the figure's edges; left out
                    when the scan stores no orientation and none is given (--orient)
  --callouts L      callouts: each label's name beside the figure with a leader line to its
                    visible surface; L is NAME[,NAME...] (as the label table names them, or
                    values) or visible (every label that shows); needs labels (docs/labels.md)
  --svg FILE        also write the figure as SVG: the rendering embedded, the annotations as
                    text and paths to move in Inkscape or Illustrator
  --sheet FILE      render a figure sheet (halo-studio-sheet: panels side by side, lettered,
                    docs/figure-sheets.md); --scene/--volume/--preset give the base scene of
                    the panels without a scene file of their own
  --save-scene FILE also write the scene that was rendered
  --list-presets    list the built-in halo templates
  --list-parameters print the table of scene parameters (docs/parameters.md holds it)
  --info FILE       print a volume's dimensions, spacing, type, value range, orientation
  --list-series PATH  list the DICOM series in a folder tree, a patient CD (its folder or its
                    DICOMDIR) or beside a file: number, modality, slices, size, date, patient,
                    study, description, UID (headers only)
  --series S        the DICOM series to load: its number in --list-series or its UID (kept in
                    the scene); default: the file's own series, else the largest
  --quiet           no progress on stderr
  --help            this text

Exit codes: 0 done, 2 usage error, 3 an input cannot be read, 4 rendering failed.
)";


// --labels, --label-table, --label-info, --label-tint.
void parseLabelOption(Args& a, const std::string& f, const std::string& v) {
    if (f == "--labels") a.labels = v;
    else if (f == "--label-table") a.labelTables.push_back(v);
    else if (f == "--label-info") a.labelInfo = v;
    else if (f == "--label-tint") {
        char* end = nullptr;
        const double t = std::strtod(v.c_str(), &end);
        if (end == v.c_str() || *end || !(t >= 0 && t <= 1)) throw UsageError{"--label-tint: a number from 0 to 1 (got '" + v + "')"};
        a.labelTint = t;
    } else {
        throw UsageError{"unknown option '" + f + "' (see --help)"};
    }
}


// --turntable N, --turntable-axis A, --turntable-degrees D, --fps F.
void parseTurntableOption(Args& a, const std::string& f, const std::string& v) {
    if (!a.turntable) a.turntable = halo::Turntable{};
    a.turntableOptions = true;
    halo::Turntable& t = *a.turntable;
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    const bool number = end != v.c_str() && !*end && std::isfinite(x);
    if (f == "--turntable") {
        if (!number || x != std::floor(x) || x < 1 || x > 100000) throw UsageError{"--turntable: frames, 1 to 100000 (got '" + v + "')"};
        t.frames = int(x);
    } else if (f == "--turntable-axis") {
        t.axis = v;
        if (t.axis != "up")
            for (char& c : t.axis) c = char(std::toupper(static_cast<unsigned char>(c)));
        try { halo::validateTurntable(t); } catch (const halo::InputError&) {
            throw UsageError{"--turntable-axis: up, S, I, L, R, P or A (got '" + v + "')"};
        }
    } else if (f == "--turntable-degrees") {
        if (!number || std::abs(x) > 3600) throw UsageError{"--turntable-degrees: -3600 to 3600 (got '" + v + "')"};
        t.degrees = x;
    } else if (f == "--fps") {
        if (!number || x != std::floor(x) || x < 1 || x > 240) throw UsageError{"--fps: frames per second, 1 to 240 (got '" + v + "')"};
        t.fps = int(x);
    } else {
        throw UsageError{"unknown option '" + f + "' (see --help)"};
    }
}


// --crop X0,Y0,Z0,X1,Y1,Z1 and --clip-plane PX,PY,PZ,NX,NY,NZ.
void parseCutOption(Args& a, const std::string& f, const std::string& v) {
    std::vector<double> n;
    std::size_t pos = 0;
    while (pos <= v.size()) {
        const std::size_t comma = std::min(v.find(',', pos), v.size());
        const std::string part = v.substr(pos, comma - pos);
        char* end = nullptr;
        const double x = std::strtod(part.c_str(), &end);
        if (part.empty() || *end || !std::isfinite(x)) throw UsageError{f + ": '" + v + "' is not six numbers separated by commas"};
        n.push_back(x);
        pos = comma + 1;
    }
    if (n.size() != 6) throw UsageError{f + ": '" + v + "' is not six numbers separated by commas"};
    if (f == "--crop") {
        const glm::dvec3 lo(n[0], n[1], n[2]), hi(n[3], n[4], n[5]);
        for (int k = 0; k < 3; ++k)
            if (!(lo[k] >= 0 && hi[k] <= 1 && lo[k] < hi[k]))
                throw UsageError{"--crop: fractions of the box, 0 <= lo < hi <= 1 on each axis (got '" + v + "')"};
        a.crop = std::pair{lo, hi};
    } else {
        halo::ClipPlane p;
        p.point = {n[0], n[1], n[2]};
        p.normal = {n[3], n[4], n[5]};
        if (!(glm::length(p.normal) > 1e-9)) throw UsageError{"--clip-plane: the normal must not be zero"};
        p.normal = glm::normalize(p.normal);
        if (int(a.planes.size()) >= halo::kMaxClipPlanes)
            throw UsageError{"--clip-plane: at most " + std::to_string(halo::kMaxClipPlanes) + " planes"};
        a.planes.push_back(p);
    }
}

// An integer option's value from lo to hi; `what` says what it counts.
int intValue(const std::string& flag, const std::string& v, long lo, long hi, const std::string& what) {
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (end == v.c_str() || *end || n < lo || n > hi)
        throw UsageError{flag + ": " + what + ", " + std::to_string(lo) + " to " + std::to_string(hi) + " (got '" + v + "')"};
    return int(n);
}

// --width-mm, --height-mm, --width-in, --height-in, --dpi, --cmyk.
void parsePrintOption(Args& a, const std::string& f, const std::string& v) {
    if (f == "--cmyk") {
        if (v.empty()) throw UsageError{"--cmyk: needs an ICC profile file"};
        a.cmyk = v;
        return;
    }
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    const bool number = end != v.c_str() && !*end && std::isfinite(x);
    if (f == "--dpi") {
        if (!number || !(x >= 1 && x <= 10000)) throw UsageError{"--dpi: dots per inch, 1 to 10000 (got '" + v + "')"};
        a.print.dpi = x;
        a.dpiGiven = true;
        return;
    }
    const bool inches = f.size() > 3 && f.compare(f.size() - 3, 3, "-in") == 0;
    const double mm = inches ? x * halo::kMmPerInch : x;
    if (!number || !(mm >= 1 && mm <= 5000))
        throw UsageError{f + ": " + (inches ? "inches, 0.04 to 196" : "millimetres, 1 to 5000") + " (got '" + v + "')"};
    double& side = f.rfind("--width", 0) == 0 ? a.print.widthMm : a.print.heightMm;
    if (side > 0) throw UsageError{f + ": the " + (f.rfind("--width", 0) == 0 ? "width" : "height") + " is already given"};
    side = mm;
}

// Options that only make sense together, or not at all together.
void checkCombinations(const Args& a) {
    if (!a.labelTables.empty() && a.labels.empty()) throw UsageError{"--label-table needs --labels FILE"};
    if (!a.help && !a.listPresets && !a.listParameters && a.info.empty() && a.labelInfo.empty() && a.listSeries.empty() && a.out.empty())
        throw UsageError{"--out FILE is required (see --help)"};
    if (!a.sweeps.empty() && !a.turntable) throw UsageError{"--sweep needs an animation: --turntable N or --animation FILE"};
    if (!a.animation.empty() && a.turntableOptions)
        throw UsageError{"--animation: give frames, axis, degrees and fps in the animation file, not also as --turntable options"};
    if (a.turntable) {
        if (!a.out.empty() && !halo::isVideoPath(a.out) && !halo::isFramePattern(a.out))
            throw UsageError{"--turntable: --out is an .mp4 or a frame pattern with %d or %04d (e.g. frames/ct_%04d.png), not '" + a.out + "'"};
        if (a.layers || a.cpu) throw UsageError{"--turntable renders flat frames with OpenGL; leave out --layers and --cpu-reference"};
    } else if (!a.out.empty() && !halo::isSupportedImageExtension(a.out)) {
        throw UsageError{"--out: '" + a.out + "' has no known image extension (.png, .tif, .exr, .jpg)"};
    }
    if (a.layers && !a.out.empty() && !halo::isLayeredImageExtension(a.out))
        throw UsageError{"--layers: '" + a.out + "' cannot hold layers; write a .tif (pages) or an .exr (parts)"};
    if (a.layers && a.cpu) throw UsageError{"--layers renders with OpenGL; leave out --cpu-reference"};
    if (!a.callouts.empty() && a.labels.empty() && a.scene.empty())
        throw UsageError{"--callouts needs labels: --labels FILE, or a scene with a label map"};
    if (!a.svg.empty() && (a.svg.size() < 4 || a.svg.compare(a.svg.size() - 4, 4, ".svg") != 0))
        throw UsageError{"--svg: '" + a.svg + "' is not an .svg file"};
    if (!a.svg.empty() && (a.layers || a.turntable || !a.sheet.empty()))
        throw UsageError{"--svg writes one flat figure; leave out --layers, --turntable and --sheet"};
    if (!a.cmyk.empty()) {
        const std::string e = std::filesystem::path(a.out).extension().string();
        if (e != ".tif" && e != ".tiff" && e != ".TIF" && e != ".TIFF")
            throw UsageError{"--cmyk: the CMYK figure is a TIFF; --out must end in .tif (got '" + a.out + "')"};
        if (a.layers) throw UsageError{"--cmyk: layers stay RGB; leave out --layers (or --cmyk)"};
    }
    if (!a.tfPreset.empty() && a.tfImport.empty()) throw UsageError{"--tf-preset: names a preset of a --tf-import FILE; give --tf-import"};
    if (!a.sheet.empty() && !a.tfImport.empty()) throw UsageError{"--tf-import: not for --sheet (a sheet's panels keep their scenes' transfer functions)"};
    if (!a.sheet.empty() && (a.size || a.layers || a.turntable || a.cpu || !a.saveScene.empty()))
        throw UsageError{"--sheet: the sheet sets the panels' size and renders flat with OpenGL; leave out --size, --layers, --turntable, --animation, --cpu-reference and --save-scene"};
}

// The options that take a file or a name and only store it.
std::string Args::*fileOption(const std::string& f) {
    static const std::pair<const char*, std::string Args::*> kOptions[] = {
        {"--scene", &Args::scene}, {"--volume", &Args::volume}, {"--preset", &Args::preset},
        {"--tf-import", &Args::tfImport}, {"--tf-preset", &Args::tfPreset}};
    for (const auto& [name, member] : kOptions)
        if (f == name) return member;
    return nullptr;
}

// How the volume is read: --gradient-smoothing S and --reconstruction R.
void parseReadingOption(Args& a, const std::string& f, const std::string& v) {
    if (f == "--reconstruction") {
        halo::Reconstruction r;
        if (!halo::parseReconstruction(v, r)) throw UsageError{"--reconstruction: auto, linear, cubic-slices or smooth (got '" + v + "')"};
        a.reconstruction = r;
        return;
    }
    char* end = nullptr;
    const double mm = std::strtod(v.c_str(), &end);
    if (v == "auto") a.gradientSmoothing = halo::kAutoGradientSmoothing;
    else if (end == v.c_str() || *end || !(mm >= 0 && mm <= halo::kMaxGradientSmoothing))
        throw UsageError{"--gradient-smoothing: auto or a sigma from 0 to 16 mm (got '" + v + "')"};
    else a.gradientSmoothing = mm;
}

} // namespace

Args parseArgs(int argc, char** argv) {
    Args a;
    auto value = [&](int& i, const char* flag) -> std::string {
        if (i + 1 >= argc) throw UsageError{std::string(flag) + " needs a value"};
        return argv[++i];
    };
    for (int i = 1; i < argc; ++i) {
        const std::string f = argv[i];
        if (f == "--help" || f == "-h") a.help = true;
        else if (std::string Args::*m = fileOption(f)) a.*m = value(i, f.c_str());
        else if (f == "--out" || f == "-o") a.out = value(i, "--out");
        else if (f == "--info") a.info = value(i, "--info");
        else if (f == "--list-series") a.listSeries = value(i, "--list-series");
        else if (f == "--series") a.series = value(i, "--series");
        else if (f == "--save-scene") a.saveScene = value(i, "--save-scene");
        else if (f == "--orient") {
            a.orient = value(i, "--orient");
            glm::dmat3 m;
            if (!halo::parseOrientation(a.orient, m))
                throw UsageError{"--orient: '" + a.orient + "' is not an orientation code (three letters, one of L/R, P/A, S/I each, e.g. LPI)"};
        } else if (f == "--color-scalar") {
            const std::string c = value(i, "--color-scalar");
            halo::ColorScalar cs;
            if (!halo::parseColorScalar(c, cs)) throw UsageError{"--color-scalar: '" + c + "' is not luminance, red, green or blue"};
            a.colorScalar = cs;
        } else if (f == "--no-volume-colors") a.noVolumeColors = true;
        else if (f == "--no-seed-crossings") a.noSeedCrossings = true;
        else if (f == "--view") {
            a.view = value(i, "--view");
            halo::StandardView v;
            if (!halo::parseStandardView(a.view, v)) throw UsageError{"--view: unknown view '" + a.view + "'"};
        } else if (f == "--size") {
            const std::string s = value(i, "--size");
            int w = 0, h = 0;
            char x = 0, extra = 0;
            if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
                throw UsageError{"--size: expected WxH, e.g. 512x512 (got '" + s + "')"};
            if (w < 1 || h < 1 || w > 16384 || h > 16384)
                throw UsageError{"--size: each side must be 1 to 16384 (got '" + s + "')"};
            a.size = {w, h};
        } else if (f == "--bits") {
            const std::string b = value(i, "--bits");
            if (b != "8" && b != "16") throw UsageError{"--bits: 8 or 16 (got '" + b + "')"};
            a.bits = std::stoi(b);
        } else if (f == "--context") {
            const std::string k = value(i, "--context");
            if (!halo::parseContextKind(k, a.context)) throw UsageError{"--context: osmesa or egl (got '" + k + "')"};
        } else if (f == "--transparent") a.transparent = true;
        else if (f == "--perspective") a.perspective = true;
        else if (f == "--sample-distance") {
            const std::string v = value(i, "--sample-distance");
            char* end = nullptr;
            const double ds = std::strtod(v.c_str(), &end);
            if (end == v.c_str() || *end || !(ds >= 0.01 && ds <= 16))
                throw UsageError{"--sample-distance: a number from 0.01 to 16 voxels (got '" + v + "')"};
            a.sampleDistance = ds;
        }
        else if (f == "--gradient-smoothing" || f == "--reconstruction") parseReadingOption(a, f, value(i, f.c_str()));
        else if (f == "--cut-face-halos") a.cutFaceHalos = true;
        else if (f == "--crop" || f == "--clip-plane") parseCutOption(a, f, value(i, f.c_str()));
        else if (f == "--generations") a.generations = intValue(f, value(i, "--generations"), 1, int(halo::param::kGenerations.hi), "halo generations over the depth");
        else if (f == "--M") a.slicesPerGeneration = intValue(f, value(i, "--M"), int(halo::param::kSlicesPerGeneration.lo), int(halo::param::kSlicesPerGeneration.hi), "slices per halo generation");
        else if (f == "--surface-subsamples")
            a.surfaceSubsamples = intValue(f, value(i, "--surface-subsamples"), 1, halo::kMaxSurfaceSubsamples, "sub-samples");
        else if (f == "--seed-substeps")
            a.seedSubsteps = intValue(f, value(i, "--seed-substeps"), 1, halo::kMaxSeedSubsteps, "seed samples per slice");
        else if (f == "--downsample")
            a.downsample = intValue(f, value(i, "--downsample"), 1, halo::kMaxSceneDownsample, "downsampling factor");
        else if (f == "--tile") a.tile = intValue(f, value(i, "--tile"), 64, 16384, "pixels");
        else if (f == "--supersample") {
            const std::string v = value(i, "--supersample");
            if (v != "auto" && v != "1" && v != "2") throw UsageError{"--supersample: auto, 1 or 2 (got '" + v + "')"};
            a.supersample = v == "auto" ? 0 : std::stoi(v);
        }
        else if (f == "--reference-size") a.referenceSize = intValue(f, value(i, "--reference-size"), 0, int(halo::param::kReferenceSize.hi), "pixels");
        else if (f.rfind("--label", 0) == 0) parseLabelOption(a, f, value(i, f.c_str()));
        else if (f == "--layers") a.layers = true;
        else if (f == "--callouts") a.callouts = value(i, "--callouts");
        else if (f == "--svg") a.svg = value(i, "--svg");
        else if (f == "--scale-bar") {
            const std::string v = value(i, "--scale-bar");
            char* end = nullptr;
            const double mm = std::strtod(v.c_str(), &end);
            if (end == v.c_str() || *end || !(mm > 0 && mm <= 10000)) throw UsageError{"--scale-bar: a length in mm, more than 0 and at most 10000 (got '" + v + "')"};
            a.scaleBarMm = mm;
        } else if (f == "--scale-bar-corner") {
            const std::string v = value(i, "--scale-bar-corner");
            halo::FigureCorner c;
            if (!halo::parseFigureCorner(v, c)) throw UsageError{"--scale-bar-corner: auto, bottom-left, bottom-right, top-left or top-right (got '" + v + "')"};
            a.scaleBarCorner = c;
        } else if (f == "--orientation-letters") a.orientationLetters = true;
        else if (f == "--dpi" || f == "--cmyk" || f == "--width-mm" || f == "--height-mm" || f == "--width-in" ||
                 f == "--height-in")
            parsePrintOption(a, f, value(i, f.c_str()));
        else if (f.rfind("--turntable", 0) == 0 || f == "--fps") parseTurntableOption(a, f, value(i, f.c_str()));
        else if (f == "--sweep") {
            const std::string v = value(i, "--sweep");
            std::string why;
            const auto w = parseSweep(v, why);
            if (!w) throw UsageError{"--sweep: " + why};
            a.sweeps.push_back(*w);
        } else if (f == "--animation") {
            a.animation = value(i, "--animation");
            if (!a.turntable) a.turntable = halo::Turntable{};
        }
        else if (f == "--sheet") a.sheet = value(i, "--sheet");
        else if (f == "--no-halos") a.noHalos = true;
        else if (f == "--cpu-reference") a.cpu = true;
        else if (f == "--quiet" || f == "-q") a.quiet = true;
        else if (f == "--list-presets") a.listPresets = true;
        else if (f == "--list-parameters") a.listParameters = true;
        else throw UsageError{"unknown option '" + f + "' (see --help)"};
    }
    checkCombinations(a);
    if (a.print.any() && !a.dpiGiven) a.print.dpi = 300;  // what publishers ask for
    return a;
}

void applyOverrides(const Args& a, halo::Scene& scene, halo::ReadReport& report) {
    if (a.noHalos) scene.halos.clear();
    if (a.size) { scene.width = a.size->first; scene.height = a.size->second; }
    if (a.print.any()) {  // before anything sees the size: halos, tiles, the file
        try {
            std::tie(scene.width, scene.height) = halo::printSizePixels(a.print, scene.width, scene.height);
        } catch (const halo::InputError& e) {
            throw halo::InputError(std::string("--width-mm/--height-mm/--dpi: ") + e.what());
        }
    }
    if (!a.cmyk.empty() && (a.transparent || scene.render.transparentBackground)) {
        scene.render.transparentBackground = false;
        std::fprintf(stderr, "halo-render: warning: --cmyk: CMYK has no alpha; the figure is flattened over the scene's background\n");
    }
    if (a.transparent) scene.render.transparentBackground = true;
    if (a.perspective) scene.camera.projection = halo::Projection::Perspective;
    if (a.sampleDistance) scene.render.sampleDistance = *a.sampleDistance;
    if (a.gradientSmoothing) scene.render.gradientSmoothing = *a.gradientSmoothing;
    if (a.cutFaceHalos) scene.clipping.cutFaceHalos = true;
    if (a.crop) { scene.clipping.cropLo = a.crop->first; scene.clipping.cropHi = a.crop->second; }
    for (const auto& p : a.planes) {
        if (int(scene.clipping.planes.size()) >= halo::kMaxClipPlanes)
            throw halo::InputError("--clip-plane: the scene already has " + std::to_string(scene.clipping.planes.size()) + " planes; at most " + std::to_string(halo::kMaxClipPlanes));
        scene.clipping.planes.push_back(p);
    }
    if (a.slicesPerGeneration) {  // the explicit alternative to the depth-paced cadence
        scene.haloSettings.slicesPerGeneration = *a.slicesPerGeneration;
        scene.haloSettings.generations = 0;
    }
    if (a.generations) scene.haloSettings.generations = *a.generations;
    if (a.referenceSize) scene.haloSettings.referenceSize = *a.referenceSize;
    if (!a.view.empty()) { report.standardView = a.view; report.hasRotation = false; }
    if (!a.orient.empty()) scene.volume.orientation = a.orient;
    if (a.colorScalar) scene.volume.colorScalar = *a.colorScalar;
    if (a.downsample) {
        if (scene.volume.path.empty())
            throw halo::InputError("--downsample: the built-in demo is generated at its size (the scene's volume.size); "
                                   "--downsample applies to a volume file");
        scene.volume.downsample = *a.downsample;
    }
    if (a.noVolumeColors) scene.render.volumeColors = false;
    if (a.noSeedCrossings) scene.render.seedCrossings = false;
    if (a.seedSubsteps > 0) scene.render.seedSubsteps = a.seedSubsteps;
    if (a.surfaceSubsamples > 0) scene.render.surfaceSubsamples = a.surfaceSubsamples;
    if (a.reconstruction) scene.render.reconstruction = *a.reconstruction;
    if (!a.labels.empty()) { scene.labels.path = a.labels; scene.labels.tables = a.labelTables; }
    if (a.labelTint) scene.labels.tint = *a.labelTint;
    if (a.scaleBarMm) scene.annotations.scaleBarMm = *a.scaleBarMm;
    if (a.scaleBarCorner) scene.annotations.scaleBarCorner = *a.scaleBarCorner;
    if (a.orientationLetters) scene.annotations.orientationLetters = true;
}


const char* helpText() { return kHelp; }

} // namespace cli
