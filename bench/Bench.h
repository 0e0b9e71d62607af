#pragma once
// The pieces every mode of halo-bench shares: options, datasets, the bench's poses and halo
// sets, frame timing and output helpers. One mode a file: Table1.cpp, Scaling.cpp, Peer.cpp, ErrorGrid.cpp
// (with ErrorReport.cpp and Plot.cpp); main.cpp dispatches. See bench/README.md.
#include "halo/Camera.h"
#include "halo/Context.h"
#include "halo/DemoVolume.h"
#include "halo/Error.h"
#include "halo/Image.h"
#include "halo/Renderer.h"
#include "halo/Scene.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"
#include "halo/Volume.h"
#include "halo/VolumeIO.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include <unistd.h>

#ifndef HALO_BENCH_DIR
#define HALO_BENCH_DIR "."
#endif
#ifndef HALO_BENCH_SHARED_DATA
#define HALO_BENCH_SHARED_DATA "../shared/data"
#endif

namespace halo::bench {

namespace fs = std::filesystem;

/// Exit codes.
constexpr int kUsage = 2, kInput = 3, kRender = 4;

struct UsageError {
    std::string msg;
};

struct Options {
    std::string mode;
    std::vector<std::string> datasets;
    std::string cthead = std::string(HALO_BENCH_SHARED_DATA) + "/cthead_unc/CThead.nhdr";
    int demoSize = 192;
    int size = 512;
    double sampleDistance = 0.5;
    int steps = 2;
    ContextKind context = ContextKind::OSMesa;
    std::string contextName = "osmesa";
    std::string csv, images, plot, workDir;
    bool quiet = false;
    int n = 4;
    int rounds = 2;
    std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    std::string xvfb = "xvfb-run -a";
    std::string peerScript = std::string(HALO_BENCH_DIR) + "/vtk_peer.py";
    std::vector<int> gridM{1, 2, 4, 8};  // error; table1's halo rows too
    std::vector<int> table1Halos{1, 4};
    std::vector<std::string> table1Rows{"halo", "whole", "preview"};  // besides the reference
    bool stages = false;
    int seedSubsteps = -1;   // -1: the scene's default
    int surfaceSubsamples = -1;  // -1: the scene's default
    int seedCrossings = -1;  // -1: the scene's default, else 0 or 1
    int profileFilter = -1;  // -1: the scene's default; 0 off, 1 on
    int referenceSize = -1;  // -1: the scene's default (512); haloSettings.referenceSize
    Reconstruction reconstruction = Reconstruction::Auto;  // --reconstruction
    std::vector<double> gridDs{0.25, 0.5, 1, 2};
    std::vector<int> gridN;  // error: empty = each template's own N
    std::vector<int> gridHalf{0, 1};
    std::vector<Reconstruction> gridRecon{Reconstruction::Linear, Reconstruction::CubicSlices};
    std::vector<int> gridSub;  // error: surface sub-samples; empty = the scene's default
    double refDs = 0.125;
    int repeat = 2;
    std::vector<std::string> presets{"depth-and-contour"};
    bool presetGiven = false;
    int viewWidth = 1000, viewHeight = 800;  // edit: the studio's view (the preview is a quarter)
    int warm = 2;  // edit: warmed after the first frames: 0 nothing, 1 one edit away, 2 and every template
    std::string stepsCsv;                    // edit: every step's times and stats
    /// scaling: the rows, demo phantom size and output size (--cases 96x512,...)
    std::vector<std::pair<int, int>> scalingCases{{96, 512}, {192, 512}, {384, 512}, {192, 256}, {192, 1024}};
    std::string fromCsv;
    bool recommend = false;
    std::string recommendJson;
    std::string cost = "auto";  // error: what "time" ranks by: wall, cpu, auto (cpu on llvmpipe)
};

/// The help text.
extern const char* const kHelp;
std::vector<std::string> splitList(const std::string& s);
int toInt(const std::string& s, const char* flag, int lo, int hi);
double toDouble(const std::string& s, const char* flag);
Options parse(int argc, char** argv);

struct Log {
    bool quiet = false;
    template <class... A>
    void operator()(const char* fmt, A... a) const {
        if (quiet) return;
        std::fprintf(stderr, fmt, a...);
        std::fflush(stderr);
    }
};

std::string today();

struct Dataset {
    std::string name;
    std::shared_ptr<Volume> volume;
    /// The orientation the scene shows it with ("LPI" for the CT head, whose file states none:
    /// its anterior view then faces the face); empty: the file's own.
    std::string orientation;
};

Dataset loadDataset(const std::string& name, const Options& o);

double median(std::vector<double> v);

/// The bench's base view: anterior, orthographic, framed by the bounding sphere so every pose
/// of a rotation shows the whole volume at the same scale.
/// `orientation` (Dataset::orientation) sets the scene's orientation and the view's axes with it.
Scene baseScene(const Volume& v, int size, double sampleDistance, const std::string& orientation = "");

/// `steps` poses about each world axis (x, y, z) through the target, at 360 k / (steps + 1)
/// degrees, k = 1..steps: a full turn sampled evenly, leaving out the base view that all three
/// rotations share (steps = 2: 120 and 240 degrees, oblique views; steps = 1: 180 degrees).
std::vector<Camera> rotationPoses(const Camera& base, int steps);

/// One halo: the paper's dark smooth halo (emissive). Four halos: that one, an occlusive depth
/// halo, a cyan glow (emissive) and a directional occlusive shadow, all on their own channels,
/// so "four" exercises both types and the directional influence.
std::vector<HaloParams> haloSet(int count);

struct Timing {
    std::vector<double> ms;
    double medianMs = 0, minMs = 0, maxMs = 0;
    /// The process's CPU time of each frame (all its threads: llvmpipe's rasteriser threads
    /// too), and its median. On a software renderer the work itself, which the load of a shared
    /// machine inflates far less than the wall time; on a GPU only the driver's part.
    std::vector<double> cpuMs;
    double medianCpuMs = 0;
    // Means over the timed frames.
    double slices = 0, chunks = 0, generations = 0, passes = 0;
    double generatedFraction = 0;  // of the frame, a generation
    double slabFraction = 0;       // of the frame, a slab pass
    double terminatedFraction = 0; // of the tiles with samples, stopped early (FrameStats::terminatedFraction)
    double raySamples = 0;         // slice samples of every ray together (FrameStats::raySamples)
    Image first;  // the first pose's image
};

/// An untimed frame of the scene at 8x the sample distance and M >= 8: it compiles the same
/// specialised programs (their defines do not depend on M or the sample distance) and allocates
/// the same targets, at a fraction of a frame's cost.
void warmUp(Renderer& r, Scene s, const Camera& pose, const RenderOptions& options = {});

/// Times one frame of the scene at `pose` into t; keeps its image if t has none yet and asked.
double timeOne(Renderer& r, Scene s, const Camera& pose, Timing& t, bool keepImage,
               const RenderOptions& options = {});

/// The generation cadence of a row: M = m slices a generation (the paper's M), or with m = 0 the
/// scenes' default, generations paced by the slices' depth (HaloSharedSettings::generations).
void setCadence(Scene& s, int m);

/// Turns the sums of timeOne into means and the median.
void finish(Timing& t);

/// Every pose once in a row, after a warm-up when asked; keeps the first pose's image when asked.
Timing timeFrames(Renderer& r, const Scene& s, const std::vector<Camera>& poses, bool keepImage, const Log& log,
                  const std::string& label, bool warm = true);

void writeIfAsked(const Options& o, const std::string& name, const Image& img);

std::ofstream openCsv(const std::string& path);

std::string fmt(const char* f, double v);

struct Bench {
    Options o;
    Log log;
    std::unique_ptr<GLContext> ctx;
    std::unique_ptr<Renderer> renderer;

    void start() {
        ctx = createHeadlessContext(o.context);
        renderer = std::make_unique<Renderer>(ctx->loader());
        std::printf("halo-bench %s, %s\n", o.mode.c_str(), today().c_str());
        std::printf("context: %s\nrenderer: %s\n", ctx->description().c_str(), renderer->glInfo().c_str());
        if (o.mode != "scaling") std::printf("viewport %dx%d\n", o.size, o.size);  // scaling: a size a row
    }

    void use(const Dataset& d) {
        renderer->setVolume(d.volume);
        const glm::ivec3 dm = d.volume->dims();
        const glm::dvec3 sp = d.volume->spacing();
        std::printf("\n%s: %dx%dx%d voxels, spacing %g x %g x %g mm\n", d.name.c_str(), dm.x, dm.y, dm.z, sp.x,
                    sp.y, sp.z);
    }

    int table1();
    int peer();
    int error();
    int edit();
    int scaling();
};

/// error mode with --from-csv: the tables, plots and recommendation from a CSV, without rendering.
int replot(const Options& o);

} // namespace halo::bench
