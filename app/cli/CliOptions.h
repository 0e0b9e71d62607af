#pragma once
// halo-render's command line: the options, their parsing and checks, and how they change the
// scene (CliOptions.cpp). halo_render.cpp runs what they ask for.
#include "halo/Animation.h"
#include "halo/Context.h"
#include "halo/PrintSize.h"
#include "halo/Scene.h"
#include "halo/SceneIO.h"
#include "halo/TiledRender.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cli {

/// Exit codes: usage error, an input cannot be read, rendering failed.
constexpr int kUsage = 2, kInput = 3, kRender = 4;

/// A command line that cannot be run; the message names the option.
struct UsageError { std::string msg; };

struct Args {
    std::string scene, volume, preset, out, info, saveScene, view, orient, labels, labelInfo, listSeries, series;
    std::vector<std::string> labelTables;
    std::string callouts, svg;  // --callouts NAME[,NAME...]|visible, --svg FILE
    std::string tfImport, tfPreset;  // --tf-import FILE, --tf-preset NAME (Slicer, ParaView)
    std::optional<double> labelTint;
    std::optional<std::pair<int, int>> size;
    std::optional<double> sampleDistance;
    std::optional<double> gradientSmoothing;
    std::optional<halo::ColorScalar> colorScalar;
    bool noVolumeColors = false, noSeedCrossings = false;
    int seedSubsteps = 0;  // 0: the scene's
    std::optional<int> downsample;  // --downsample N (1 to 16): the scene's volume.downsample
    int surfaceSubsamples = 0;  // 0: the scene's
    std::optional<halo::Reconstruction> reconstruction;  // --reconstruction; unset: the scene's
    std::optional<int> slicesPerGeneration, generations, referenceSize;
    int tile = halo::kDefaultMaxTile;
    int supersample = 0;  // --supersample: 0 auto (halo::exportSupersample), 1 or 2
    std::optional<halo::Turntable> turntable;
    std::string animation;                  // --animation FILE
    std::string sheet;                      // --sheet FILE: a figure sheet (CliSheet.h)
    bool turntableOptions = false;          // some --turntable* or --fps given
    std::vector<halo::HaloSweep> sweeps;    // --sweep
    std::optional<std::pair<glm::dvec3, glm::dvec3>> crop;
    bool cutFaceHalos = false;
    std::optional<double> scaleBarMm;             // --scale-bar MM
    std::optional<halo::FigureCorner> scaleBarCorner;
    bool orientationLetters = false;
    std::vector<halo::ClipPlane> planes;
    int bits = 8;
    halo::PrintSize print;      // --width-mm/-in, --height-mm/-in; print.dpi: --dpi or 300 with a size
    bool dpiGiven = false;      // --dpi
    std::string cmyk;           // --cmyk PROFILE.icc
    bool transparent = false, perspective = false, noHalos = false, cpu = false, quiet = false, layers = false,
         listPresets = false, listParameters = false, help = false;
    halo::ContextKind context = halo::ContextKind::OSMesa;
};


/// The text of --help.
const char* helpText();
/// Parses and checks the command line. Throws UsageError naming the option and the problem.
Args parseArgs(int argc, char** argv);
/// The command line's settings over the scene's. Throws InputError (too many clip planes).
void applyOverrides(const Args& a, halo::Scene& scene, halo::ReadReport& report);

} // namespace cli
