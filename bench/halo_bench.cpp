// halo-bench: the benchmarks (Table 1 of the paper as ratios, the VTK peer, error against run time).
//   table1  the paper's Table 1: the reference renderer against the halo renderer at M = 1, 2, 4, 8
//           with one and with four halos, median frame times over rotations about each axis.
//   peer    our reference renderer against VTK's GPU ray-cast volume mapper (bench/vtk_peer.py,
//           run under Xvfb) at equal settings, in the same invocation, with the ratio.
//   error   image error (RMSE, max, SSIM) against a converged reference (M = 1, ds = 0.125) over a
//           grid of M, ds and N, against frame time: a CSV, a table and a PNG with the Pareto front.
// Every frame time is FrameStats::milliseconds (render() including glFinish); a warm-up frame per
// configuration (program compilation, target allocation) is not counted. See bench/README.md.
// Exit codes: 0 done, 2 usage error, 3 an input cannot be read, 4 rendering or the peer failed.
#include "halo/Camera.h"
#include "halo/Context.h"
#include "halo/DemoVolume.h"
#include "halo/Error.h"
#include "halo/Image.h"
#include "halo/Renderer.h"
#include "halo/Scene.h"
#include "halo/SceneIO.h"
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

namespace fs = std::filesystem;
using namespace halo;

namespace {

constexpr int kUsage = 2, kInput = 3, kRender = 4;

const char* kHelp = R"(halo-bench: benchmarks of the halo renderer.

Usage:
  halo-bench table1 [options]   reference vs halo renderer at M = 1,2,4,8 (N = 4), 1 and 4 halos
  halo-bench peer   [options]   our reference renderer vs VTK's GPU ray-cast mapper, same run
  halo-bench error  [options]   error against run time over M, ds, N; CSV, table, Pareto plot

Common options:
  --dataset LIST    comma list of cthead, demo or volume files (table1, peer: cthead,demo;
                    error: demo)
  --cthead FILE     the CT head (default: <shared>/data/cthead_unc/CThead.nhdr)
  --demo-size N     size of the demo phantom (default 192)
  --size N          viewport N x N (default 512)
  --sample-distance DS   object sample distance in voxels (table1, peer; default 0.5)
  --steps S         poses per rotation axis; frames = 3 S (default 2; table1, peer)
  --context KIND    osmesa (default) or egl
  --csv FILE        write the mode's rows as CSV
  --images DIR      write the first pose's image of every configuration (PNG)
  --quiet           no progress lines on stderr

table1:
  --N N             spreading passes (default 4)
peer:
  --rounds R        alternate ours/VTK R times (default 2), medians over all frames
  --python EXE      Python with VTK (default /usr/bin/python3)
  --xvfb CMD        wrapper giving VTK an X display (default "xvfb-run -a"; "" for none)
  --peer-script F   default <source>/bench/vtk_peer.py
  --work-dir DIR    where the volume and frame list for VTK go (default: a temp folder)
error:
  --M LIST          default 1,2,4,8
  --ds LIST         default 0.25,0.5,1,2
  --N LIST          default 2,3,4,5
  --half-res LIST   halo field at full (0) and/or half (1) resolution; default 0,1
  --ref-ds DS       sample distance of the converged reference (default 0.125; M = 1)
  --repeat R        timed frames per configuration (default 3)
  --preset NAME     halo preset (default depth-and-contour)
  --plot FILE.png   the error-vs-time plot with the Pareto front
  --from-csv FILE   no rendering: redraw --plot from a CSV this mode wrote
)";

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
    std::vector<int> gridM{1, 2, 4, 8};
    std::vector<double> gridDs{0.25, 0.5, 1, 2};
    std::vector<int> gridN{2, 3, 4, 5};
    std::vector<int> gridHalf{0, 1};
    double refDs = 0.125;
    int repeat = 3;
    std::string preset = "depth-and-contour";
    std::string fromCsv;
};

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

int toInt(const std::string& s, const char* flag, int lo, int hi) {
    try {
        std::size_t pos = 0;
        const int v = std::stoi(s, &pos);
        if (pos == s.size() && v >= lo && v <= hi) return v;
    } catch (...) {
    }
    throw UsageError{std::string(flag) + " wants an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + s + "'"};
}

double toDouble(const std::string& s, const char* flag) {
    try {
        std::size_t pos = 0;
        const double v = std::stod(s, &pos);
        if (pos == s.size() && v > 0 && std::isfinite(v)) return v;
    } catch (...) {
    }
    throw UsageError{std::string(flag) + " wants a positive number, got '" + s + "'"};
}

Options parse(int argc, char** argv) {
    Options o;
    if (argc < 2) throw UsageError{"no mode given (table1, peer or error)"};
    o.mode = argv[1];
    if (o.mode == "--help" || o.mode == "-h") {
        std::cout << kHelp;
        std::exit(0);
    }
    if (o.mode != "table1" && o.mode != "peer" && o.mode != "error")
        throw UsageError{"unknown mode '" + o.mode + "' (table1, peer or error)"};
    auto value = [&](int& i, const char* flag) -> std::string {
        if (i + 1 >= argc) throw UsageError{std::string(flag) + " needs a value"};
        return argv[++i];
    };
    for (int i = 2; i < argc; ++i) {
        const std::string f = argv[i];
        if (f == "--help" || f == "-h") {
            std::cout << kHelp;
            std::exit(0);
        } else if (f == "--dataset") o.datasets = splitList(value(i, "--dataset"));
        else if (f == "--cthead") o.cthead = value(i, "--cthead");
        else if (f == "--demo-size") o.demoSize = toInt(value(i, "--demo-size"), "--demo-size", 8, 1024);
        else if (f == "--size") o.size = toInt(value(i, "--size"), "--size", 1, 16384);
        else if (f == "--sample-distance") o.sampleDistance = toDouble(value(i, "--sample-distance"), "--sample-distance");
        else if (f == "--steps") o.steps = toInt(value(i, "--steps"), "--steps", 1, 3600);
        else if (f == "--context") {
            o.contextName = value(i, "--context");
            if (!parseContextKind(o.contextName, o.context))
                throw UsageError{"--context wants osmesa or egl, got '" + o.contextName + "'"};
        } else if (f == "--csv") o.csv = value(i, "--csv");
        else if (f == "--images") o.images = value(i, "--images");
        else if (f == "--plot") o.plot = value(i, "--plot");
        else if (f == "--from-csv") o.fromCsv = value(i, "--from-csv");
        else if (f == "--work-dir") o.workDir = value(i, "--work-dir");
        else if (f == "--quiet") o.quiet = true;
        else if (f == "--N" && o.mode != "error") o.n = toInt(value(i, "--N"), "--N", 0, 16);
        else if (f == "--rounds") o.rounds = toInt(value(i, "--rounds"), "--rounds", 1, 100);
        else if (f == "--python") o.python = value(i, "--python");
        else if (f == "--xvfb") o.xvfb = value(i, "--xvfb");
        else if (f == "--peer-script") o.peerScript = value(i, "--peer-script");
        else if (f == "--M") {
            o.gridM.clear();
            for (const auto& s : splitList(value(i, "--M"))) o.gridM.push_back(toInt(s, "--M", 1, 4096));
        } else if (f == "--ds") {
            o.gridDs.clear();
            for (const auto& s : splitList(value(i, "--ds"))) o.gridDs.push_back(toDouble(s, "--ds"));
        } else if (f == "--N") {
            o.gridN.clear();
            for (const auto& s : splitList(value(i, "--N"))) o.gridN.push_back(toInt(s, "--N", 0, 16));
        } else if (f == "--half-res") {
            o.gridHalf.clear();
            for (const auto& s : splitList(value(i, "--half-res"))) o.gridHalf.push_back(toInt(s, "--half-res", 0, 1));
        } else if (f == "--ref-ds") o.refDs = toDouble(value(i, "--ref-ds"), "--ref-ds");
        else if (f == "--repeat") o.repeat = toInt(value(i, "--repeat"), "--repeat", 1, 1000);
        else if (f == "--preset") o.preset = value(i, "--preset");
        else throw UsageError{"unknown option '" + f + "'"};
    }
    if (o.datasets.empty()) o.datasets = o.mode == "error" ? std::vector<std::string>{"demo"}
                                                           : std::vector<std::string>{"cthead", "demo"};
    if (o.mode == "error" && (o.gridM.empty() || o.gridDs.empty() || o.gridN.empty() || o.gridHalf.empty()))
        throw UsageError{"--M, --ds, --N and --half-res need at least one value each"};
    return o;
}

// ---------------------------------------------------------------------------------------------
// Shared pieces

struct Log {
    bool quiet = false;
    template <class... A>
    void operator()(const char* fmt, A... a) const {
        if (quiet) return;
        std::fprintf(stderr, fmt, a...);
        std::fflush(stderr);
    }
};

std::string today() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", std::localtime(&t));
    return buf;
}

struct Dataset {
    std::string name;
    std::shared_ptr<Volume> volume;
};

Dataset loadDataset(const std::string& name, const Options& o) {
    Dataset d;
    d.name = name;
    if (name == "demo") {
        d.volume = std::make_shared<Volume>(makeDemoVolume(o.demoSize));
        if (o.demoSize != 192) d.name = "demo" + std::to_string(o.demoSize);
    } else {
        const std::string path = name == "cthead" ? o.cthead : name;
        d.volume = std::make_shared<Volume>(loadVolume(path));
        if (name != "cthead") d.name = fs::path(name).stem().string();
    }
    return d;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The bench's base view: anterior, orthographic, framed by the bounding sphere so every pose
/// of a rotation shows the whole volume at the same scale.
Scene baseScene(const Volume& v, int size, double sampleDistance) {
    Scene s = defaultScene(v);
    s.width = s.height = size;
    s.render.sampleDistance = sampleDistance;
    s.halos.clear();
    s.camera.projection = Projection::Orthographic;
    s.camera.setStandardView(StandardView::Anterior, v.extent());
    const double diameter = glm::length(v.extent());
    s.camera.target = glm::dvec3(0);
    s.camera.orthoHeight = diameter * 1.02;
    s.camera.distance = diameter;
    return s;
}

/// `steps` poses about each world axis (x, y, z) through the target, at 360 k / (steps + 1)
/// degrees, k = 1..steps: a full turn sampled evenly, leaving out the base view that all three
/// rotations share (steps = 2: 120 and 240 degrees, oblique views; steps = 1: 180 degrees).
std::vector<Camera> rotationPoses(const Camera& base, int steps) {
    std::vector<Camera> poses;
    const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const auto& axis : axes)
        for (int i = 0; i < steps; ++i) {
            Camera c = base;
            const double a = glm::radians(360.0 * (i + 1) / (steps + 1));
            c.rotation = glm::normalize(glm::angleAxis(a, axis) * base.rotation);
            poses.push_back(c);
        }
    return poses;
}

/// One halo: the paper's dark smooth halo (emissive). Four halos: that one, an occlusive depth
/// halo, a cyan glow (emissive) and a directional occlusive shadow, all on their own channels,
/// so "four" exercises both types and the directional influence.
std::vector<HaloParams> haloSet(int count) {
    std::vector<HaloParams> h{builtinPreset("dark-depth-halo").halos.at(0),
                              builtinPreset("depth-and-contour").halos.at(0),
                              builtinPreset("cyan-glow").halos.at(0),
                              builtinPreset("directional-shadow").halos.at(0)};
    h.resize(std::size_t(std::clamp(count, 0, kMaxHalos)));
    return h;
}

struct Timing {
    std::vector<double> ms;
    double medianMs = 0, minMs = 0, maxMs = 0;
    // Means over the timed frames.
    double slices = 0, chunks = 0, generations = 0, passes = 0;
    Image first;  // the first pose's image
};

/// An untimed frame of the scene at 8x the sample distance and M >= 8: it compiles the same
/// specialised programs (their defines do not depend on M or the sample distance) and allocates
/// the same targets, at a fraction of a frame's cost.
void warmUp(Renderer& r, Scene s, const Camera& pose) {
    s.camera = pose;
    s.render.sampleDistance *= 8;
    s.haloSettings.slicesPerGeneration = std::max(8, s.haloSettings.slicesPerGeneration);
    r.render(s, s.width, s.height);
}

/// Times one frame of the scene at `pose` into t; keeps its image if t has none yet and asked.
double timeOne(Renderer& r, Scene s, const Camera& pose, Timing& t, bool keepImage) {
    s.camera = pose;
    const FrameStats st = r.render(s, s.width, s.height);
    if (keepImage && t.first.width == 0) t.first = r.readImage();
    t.ms.push_back(st.milliseconds);
    t.slices += st.slices;
    t.chunks += st.chunks;
    t.generations += st.generations;
    t.passes += st.passes;
    return st.milliseconds;
}

/// Turns the sums of timeOne into means and the median.
void finish(Timing& t) {
    const double n = double(std::max<std::size_t>(1, t.ms.size()));
    t.slices /= n;
    t.chunks /= n;
    t.generations /= n;
    t.passes /= n;
    t.medianMs = median(t.ms);
    if (!t.ms.empty()) {
        t.minMs = *std::min_element(t.ms.begin(), t.ms.end());
        t.maxMs = *std::max_element(t.ms.begin(), t.ms.end());
    }
}

/// Every pose once in a row, after a warm-up when asked; keeps the first pose's image when asked.
Timing timeFrames(Renderer& r, const Scene& s, const std::vector<Camera>& poses, bool keepImage, const Log& log,
                  const std::string& label, bool warm = true) {
    Timing t;
    if (warm) warmUp(r, s, poses.at(0));
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const double ms = timeOne(r, s, poses[i], t, keepImage);
        log("\r  %-34s frame %zu/%zu  %8.1f ms", label.c_str(), i + 1, poses.size(), ms);
    }
    log("\n");
    finish(t);
    return t;
}

void writeIfAsked(const Options& o, const std::string& name, const Image& img) {
    if (o.images.empty() || img.width == 0) return;
    fs::create_directories(o.images);
    writeImage((fs::path(o.images) / (name + ".png")).string(), img);
}

std::ofstream openCsv(const std::string& path) {
    std::ofstream f(path);
    if (!f) throw InputError(path + ": cannot write the CSV");
    return f;
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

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
        std::printf("viewport %dx%d\n", o.size, o.size);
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
};

// ---------------------------------------------------------------------------------------------
// Table 1

struct PaperRow {
    int m;
    double fps, percent;
};
constexpr double kPaperReferenceFps = 29.34;
constexpr PaperRow kPaper[] = {{1, 4.65, 15.85}, {2, 7.72, 26.31}, {4, 10.26, 34.97}, {8, 12.59, 42.91}};

int Bench::table1() {
    std::ofstream csv;
    if (!o.csv.empty()) {
        csv = openCsv(o.csv);
        csv << "dataset,config,M,halos,median_ms,fps,percent_of_reference\n";
    }
    std::printf("Table 1: ds = %g voxel, N = %d, %d poses about each of x, y, z (%d frames a row), "
                "median frame times\n",
                o.sampleDistance, o.n, o.steps, 3 * o.steps);
    for (const std::string& name : o.datasets) {
        const Dataset d = loadDataset(name, o);
        use(d);
        const Scene base = baseScene(*d.volume, o.size, o.sampleDistance);
        const auto poses = rotationPoses(base.camera, o.steps);

        struct Row {
            std::string config;
            int m = 0, halos = 0;
            Scene scene;
            Timing t;
        };
        std::vector<Row> rows;
        rows.push_back({"reference", 0, 0, base, {}});
        Scene noEt = base;
        noEt.render.earlyTermination = 1.0;
        rows.push_back({"reference_no_early_termination", 0, 0, noEt, {}});
        for (int halos : {1, 4})
            for (const PaperRow& p : kPaper) {
                Scene s = base;
                s.halos = haloSet(halos);
                s.haloSettings.slicesPerGeneration = p.m;
                s.haloSettings.spreadingPasses = o.n;
                rows.push_back({"halo", p.m, halos, s, {}});
            }
        // Interleaved: at each pose every configuration renders once, so a change of the shared
        // machine's load during the run falls on all rows alike.
        for (Row& r : rows) warmUp(*renderer, r.scene, poses[0]);
        for (std::size_t i = 0; i < poses.size(); ++i)
            for (std::size_t k = 0; k < rows.size(); ++k) {
                const double ms = timeOne(*renderer, rows[k].scene, poses[i], rows[k].t, !o.images.empty());
                log("\r  pose %zu/%zu  configuration %zu/%zu  %8.1f ms   ", i + 1, poses.size(), k + 1, rows.size(), ms);
            }
        log("\n");
        for (Row& r : rows) {
            finish(r.t);
            writeIfAsked(o, d.name + "_" + r.config + (r.halos ? "_M" + std::to_string(r.m) + "_h" + std::to_string(r.halos) : ""),
                         r.t.first);
        }
        const Row& ref = rows[0];
        const double refMs = ref.t.medianMs;
        std::printf("\n%-8s %-31s %2s %5s %7s %6s %5s %6s %10s %17s %8s %8s | %9s %8s\n", "dataset", "config", "M",
                    "halos", "slices", "chunks", "gens", "passes", "median ms", "(min - max)", "fps", "% ref", "paper fps",
                    "paper %");
        for (const Row& r : rows) {
            const double fps = 1000.0 / r.t.medianMs, pct = 100.0 * refMs / r.t.medianMs;
            std::string paperFps = "", paperPct = "";
            if (r.config == "reference") paperFps = fmt("%.2f", kPaperReferenceFps), paperPct = "100.00";
            for (const PaperRow& p : kPaper)
                if (r.config == "halo" && r.m == p.m) paperFps = fmt("%.2f", p.fps), paperPct = fmt("%.2f", p.percent);
            const std::string range = "(" + fmt("%.0f", r.t.minMs) + " - " + fmt("%.0f", r.t.maxMs) + ")";
            std::printf("%-8s %-31s %2s %5d %7.0f %6.0f %5.0f %6.0f %10.1f %17s %8.3f %8.2f | %9s %8s\n", d.name.c_str(),
                        r.config.c_str(), r.m ? std::to_string(r.m).c_str() : "-", r.halos, r.t.slices, r.t.chunks,
                        r.t.generations, r.t.passes, r.t.medianMs, range.c_str(), fps, pct, paperFps.c_str(),
                        paperPct.c_str());
            if (csv)
                csv << d.name << ',' << r.config << ',' << (r.m ? std::to_string(r.m) : "") << ',' << r.halos << ','
                    << fmt("%.3f", r.t.medianMs) << ',' << fmt("%.4f", fps) << ',' << fmt("%.2f", pct) << '\n';
        }

        // Where the time goes: t(M) = a + b * G over the four M (least squares), G the generations
        // a frame runs. a is the slab work (sampling, shading, seeding every slice, no early
        // termination), b the cost of one generation (gradient + N spreading + update passes).
        std::printf("\nwhere the time goes (%s; fit of median ms = a + b * generations over M):\n", d.name.c_str());
        const Row& noEtRow = rows[1];
        for (int halos : {1, 4}) {
            std::vector<double> x, y;
            for (const Row& r : rows)
                if (r.config == "halo" && r.halos == halos) x.push_back(r.t.generations), y.push_back(r.t.medianMs);
            const double n = double(x.size());
            const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
            double sxy = 0, sxx = 0;
            for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
            const double b = sxx > 0 ? sxy / sxx : 0, a = my - b * mx;
            std::printf("  %d halo%s: slab work a = %.0f ms (reference %.0f ms, reference without early termination "
                        "%.0f ms); one generation b = %.2f ms = %d passes of %.2f ms;\n"
                        "           at M = 4 the generations are %.0f%% of the frame\n",
                        halos, halos > 1 ? "s" : " ", a, refMs, noEtRow.t.medianMs, b, o.n + 2, b / (o.n + 2),
                        [&] {
                            for (const Row& r : rows)
                                if (r.config == "halo" && r.halos == halos && r.m == 4)
                                    return 100.0 * b * r.t.generations / r.t.medianMs;
                            return 0.0;
                        }());
        }
        double m4h1 = 0, m4h4 = 0;
        for (const Row& r : rows)
            if (r.config == "halo" && r.m == 4) (r.halos == 1 ? m4h1 : m4h4) = r.t.medianMs;
        std::printf("  four halos / one halo at M = 4: %.3fx (goal <= 1.1x); M = 4 at %.1f%% of the reference "
                    "(goal >= 70%%, paper 34.97%%)\n",
                    m4h4 / m4h1, 100.0 * refMs / m4h4);
    }
    return 0;
}

// ---------------------------------------------------------------------------------------------
// Peer: VTK's GPU ray caster

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

/// The volume as the renderer uploads it: normalised over its value range to uint16.
void writeNormalizedRaw(const Volume& v, const std::string& path) {
    const glm::ivec3 d = v.dims();
    std::vector<std::uint16_t> out(v.voxelCount());
    const double lo = v.minValue(), hi = v.maxValue();
    const double scale = hi > lo ? 65535.0 / (hi - lo) : 0.0;
    std::size_t i = 0;
    for (int z = 0; z < d.z; ++z)
        for (int y = 0; y < d.y; ++y)
            for (int x = 0; x < d.x; ++x, ++i) {
                const double val = v.value(x, y, z);
                out[i] = std::isfinite(val) ? std::uint16_t(std::clamp((val - lo) * scale + 0.5, 0.0, 65535.0)) : 0;
            }
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(out.data()), std::streamsize(out.size() * 2));
    if (!f) throw InputError(path + ": cannot write");
}

nlohmann::json poseJson(const Camera& c) {
    const glm::dvec3 eye = c.eye(), up = c.rotation * glm::dvec3(0, 1, 0);
    return {{"position", {eye.x, eye.y, eye.z}},
            {"focal_point", {c.target.x, c.target.y, c.target.z}},
            {"view_up", {up.x, up.y, up.z}},
            {"parallel_scale", c.orthoHeight * 0.5}};
}

int Bench::peer() {
    std::ofstream csv;
    if (!o.csv.empty()) {
        csv = openCsv(o.csv);
        csv << "dataset,renderer,median_ms,fps,frames,vtk_over_ours\n";
    }
    const std::string work = o.workDir.empty() ? (fs::temp_directory_path() / ("halo-bench-peer-" + std::to_string(::getpid()))).string()
                                               : o.workDir;
    fs::create_directories(work);
    std::printf("Peer: our reference renderer vs VTK vtkGPUVolumeRayCastMapper, ds = %g voxel, shading on, "
                "%d poses per axis, %d rounds alternating, work dir %s\n",
                o.sampleDistance, o.steps, o.rounds, work.c_str());
    int status = 0;
    for (const std::string& name : o.datasets) {
        const Dataset d = loadDataset(name, o);
        use(d);
        Scene s = baseScene(*d.volume, o.size, o.sampleDistance);
        // VTK's ray caster stops at alpha > 1 - 1/255; use the same threshold.
        s.render.earlyTermination = 1.0 - 1.0 / 255.0;
        const auto poses = rotationPoses(s.camera, o.steps);
        const Volume& v = *d.volume;
        const std::string raw = work + "/" + d.name + ".raw";
        writeNormalizedRaw(v, raw);
        nlohmann::json spec;
        spec["volume"] = {{"path", raw},
                          {"dims", {v.dims().x, v.dims().y, v.dims().z}},
                          {"spacing", {v.spacing().x, v.spacing().y, v.spacing().z}}};
        nlohmann::json tf = nlohmann::json::array();
        for (const ColorPoint& p : s.transferFunction.points())
            tf.push_back({{"value", p.pos * 65535.0}, {"rgba", {p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a}}});
        spec["transfer_function"] = tf;
        const Lighting& L = s.render.lighting;
        spec["shading"] = {{"enabled", s.render.shading}, {"ambient", L.ambient}, {"diffuse", L.diffuse},
                           {"specular", L.specular}, {"shininess", L.shininess}};
        spec["sample_distance_mm"] = o.sampleDistance * v.unitLength();
        spec["opacity_unit_distance_mm"] = v.unitLength();
        spec["background"] = {s.render.background.r, s.render.background.g, s.render.background.b};
        spec["size"] = {o.size, o.size};
        nlohmann::json pj = nlohmann::json::array();
        for (const Camera& c : poses) pj.push_back(poseJson(c));
        spec["poses"] = pj;
        spec["warmup"] = 1;
        const std::string vtkImage = work + "/" + d.name + "_vtk.png";
        spec["image"] = vtkImage;
        const std::string specPath = work + "/" + d.name + "_spec.json";
        {
            std::ofstream f(specPath);
            f << spec.dump(1);
        }

        std::vector<double> ours, theirs;
        std::string vtkGl;
        Image ourImage;
        for (int round = 0; round < o.rounds; ++round) {
            Timing t = timeFrames(*renderer, s, poses, round == 0, log, "ours (round " + std::to_string(round + 1) + ")");
            if (round == 0) ourImage = t.first;
            ours.insert(ours.end(), t.ms.begin(), t.ms.end());
            const std::string resultPath = work + "/" + d.name + "_vtk_result.json";
            fs::remove(resultPath);
            std::string cmd;
            if (!o.xvfb.empty())
                cmd = o.xvfb + " -s " + shellQuote("-screen 0 " + std::to_string(std::max(o.size, 64) + 16) + "x" +
                                                    std::to_string(std::max(o.size, 64) + 16) + "x24") + " ";
            cmd += shellQuote(o.python) + " " + shellQuote(o.peerScript) + " " + shellQuote(specPath) + " " +
                   shellQuote(resultPath) + (round == 0 ? "" : " --no-image") + (o.quiet ? " --quiet" : "");
            log("  vtk (round %d): %s\n", round + 1, cmd.c_str());
            const int rc = std::system(cmd.c_str());
            std::ifstream rf(resultPath);
            if (rc != 0 || !rf) {
                std::fprintf(stderr, "halo-bench: the VTK peer failed (exit %d): %s\n", rc, cmd.c_str());
                return kRender;
            }
            nlohmann::json res = nlohmann::json::parse(rf);
            for (double ms : res.at("frame_ms")) theirs.push_back(ms);
            vtkGl = res.value("gl_renderer", std::string("?")) + ", " + res.value("gl_version", std::string("?"));
        }
        const double mo = median(ours), mt = median(theirs);
        std::printf("\n%-8s %-44s %10s %8s %7s\n", "dataset", "renderer", "median ms", "fps", "frames");
        std::printf("%-8s %-44s %10.1f %8.3f %7zu\n", d.name.c_str(), "halo reference (no halos)", mo, 1000.0 / mo, ours.size());
        std::printf("%-8s %-44s %10.1f %8.3f %7zu\n", d.name.c_str(), "VTK vtkGPUVolumeRayCastMapper", mt, 1000.0 / mt,
                    theirs.size());
        std::printf("VTK's GL: %s\n", vtkGl.c_str());
        std::printf("ratio: VTK time / our time = %.3f (ours is %.2fx %s)\n", mt / mo, mt >= mo ? mt / mo : mo / mt,
                    mt >= mo ? "faster" : "slower");
        if (csv) {
            csv << d.name << ",halo_reference," << fmt("%.3f", mo) << ',' << fmt("%.4f", 1000.0 / mo) << ','
                << ours.size() << ',' << fmt("%.4f", mt / mo) << '\n';
            csv << d.name << ",vtk_gpu_raycast," << fmt("%.3f", mt) << ',' << fmt("%.4f", 1000.0 / mt) << ','
                << theirs.size() << ',' << fmt("%.4f", mt / mo) << '\n';
        }
        // The same pose from both: how close the settings are.
        try {
            const Image theirsImg = readImage(vtkImage);
            const Image ourOpaque = overBackground(ourImage, glm::dvec3(s.render.background));
            const ImageDifference diff = compareImages(ourOpaque, theirsImg);
            std::printf("first pose, ours vs VTK: RMSE %.4f, max %.3f, SSIM %.4f\n", diff.rmse, diff.maxAbs, diff.ssim);
            writeIfAsked(o, d.name + "_peer_ours", ourOpaque);
            writeIfAsked(o, d.name + "_peer_vtk", theirsImg);
            writeIfAsked(o, d.name + "_peer_diff_x4", differenceImage(ourOpaque, theirsImg, 4.0f));
        } catch (const Error& e) {
            std::printf("first pose comparison failed: %s\n", e.what());
        }
    }
    if (o.workDir.empty()) fs::remove_all(work);
    return status;
}

// ---------------------------------------------------------------------------------------------
// Error against run time

struct GridPoint {
    int m = 0, n = 0;
    bool half = false;
    double ds = 0;
    double ms = 0;
    ImageDifference err;
    bool pareto = false;
};

/// Marks the points no other point beats in both time and RMSE.
void markPareto(std::vector<GridPoint>& pts) {
    for (auto& p : pts) {
        p.pareto = true;
        for (const auto& q : pts)
            if (&q != &p && q.ms <= p.ms && q.err.rmse <= p.err.rmse && (q.ms < p.ms || q.err.rmse < p.err.rmse)) {
                p.pareto = false;
                break;
            }
    }
}

std::string pointLabel(const GridPoint& p) {
    std::ostringstream s;
    s << "M" << p.m << " ds" << p.ds << " N" << p.n << (p.half ? " half" : "");
    return s.str();
}

/// The error-vs-time scatter, log-log, colour by M, Pareto front joined and labelled.
void drawPlot(const std::string& path, const std::vector<GridPoint>& pts, const std::string& title,
              double refMs, const GridPoint* deflt) {
    using namespace OIIO;
    const int W = 1100, H = 720, L = 95, R = 200, T = 60, B = 75;
    ImageBuf img(ImageSpec(W, H, 3, TypeDesc::UINT8));
    const float white[3] = {1, 1, 1}, black[3] = {0, 0, 0}, grey[3] = {0.85f, 0.85f, 0.85f},
                dark[3] = {0.35f, 0.35f, 0.35f};
    ImageBufAlgo::fill(img, white);
    const char* font = "DejaVuSans";
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : pts) {
        x0 = std::min(x0, p.ms), x1 = std::max(x1, p.ms);
        const double e = std::max(p.err.rmse, 1e-6);
        y0 = std::min(y0, e), y1 = std::max(y1, e);
    }
    if (refMs > 0) x1 = std::max(x1, refMs);
    const double lx0 = std::floor(std::log10(x0) * 4) / 4, lx1 = std::ceil(std::log10(x1) * 4) / 4 + 1e-9;
    const double ly0 = std::floor(std::log10(y0) * 4) / 4, ly1 = std::ceil(std::log10(y1) * 4) / 4 + 1e-9;
    auto px = [&](double ms) { return L + int((std::log10(ms) - lx0) / (lx1 - lx0) * (W - L - R)); };
    auto py = [&](double e) {
        return H - B - int((std::log10(std::max(e, 1e-6)) - ly0) / (ly1 - ly0) * (H - T - B));
    };
    // Grid and ticks at 1, 2, 5 x 10^k.
    for (int k = int(std::floor(lx0)); k <= int(std::ceil(lx1)); ++k)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, k);
            if (std::log10(v) < lx0 || std::log10(v) > lx1) continue;
            const int x = px(v);
            ImageBufAlgo::render_line(img, x, T, x, H - B, grey);
            std::ostringstream s;
            s << v;
            ImageBufAlgo::render_text(img, x, H - B + 20, s.str(), 14, font, black, ImageBufAlgo::TextAlignX::Center);
        }
    for (int k = int(std::floor(ly0)); k <= int(std::ceil(ly1)); ++k)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, k);
            if (std::log10(v) < ly0 || std::log10(v) > ly1) continue;
            const int y = py(v);
            ImageBufAlgo::render_line(img, L, y, W - R, y, grey);
            std::ostringstream s;
            s << v;
            ImageBufAlgo::render_text(img, L - 6, y + 5, s.str(), 14, font, black, ImageBufAlgo::TextAlignX::Right);
        }
    ImageBufAlgo::render_box(img, L, T, W - R, H - B, black);
    ImageBufAlgo::render_text(img, (L + W - R) / 2, H - 22, "frame time (ms, log scale)", 16, font, black,
                              ImageBufAlgo::TextAlignX::Center);
    ImageBufAlgo::render_text(img, L, T - 12, "RMSE against the converged image (log scale)", 16, font, black);
    ImageBufAlgo::render_text(img, W / 2, 24, title, 17, font, black, ImageBufAlgo::TextAlignX::Center);
    // The converged reference's time and a quarter of it.
    if (refMs > 0)
        for (double f : {1.0, 0.25}) {
            const double v = refMs * f;
            if (std::log10(v) < lx0 || std::log10(v) > lx1) continue;
            const int x = px(v);
            for (int y = T; y < H - B; y += 10) ImageBufAlgo::render_line(img, x, y, x, std::min(y + 5, H - B), dark);
            ImageBufAlgo::render_text(img, x - 4, T + 16 + (f < 1 ? 18 : 0),
                                      f < 1 ? "1/4 of the converged time" : "converged reference (N4)", 13, font, dark,
                                      ImageBufAlgo::TextAlignX::Right);
        }
    const float colours[4][3] = {{0.12f, 0.47f, 0.71f}, {1.0f, 0.5f, 0.05f}, {0.17f, 0.63f, 0.17f}, {0.84f, 0.15f, 0.16f}};
    auto colourOf = [&](int m) -> const float* {
        const int i = m <= 1 ? 0 : m <= 2 ? 1 : m <= 4 ? 2 : 3;
        return colours[i];
    };
    // Pareto front: a staircase through the front points in time order.
    std::vector<const GridPoint*> front;
    for (const auto& p : pts)
        if (p.pareto) front.push_back(&p);
    std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->ms < b->ms; });
    for (std::size_t i = 0; i + 1 < front.size(); ++i) {
        const int xa = px(front[i]->ms), ya = py(front[i]->err.rmse), xb = px(front[i + 1]->ms),
                  yb = py(front[i + 1]->err.rmse);
        for (int w = 0; w < 2; ++w) {
            ImageBufAlgo::render_line(img, xa, ya + w, xb, ya + w, black);
            ImageBufAlgo::render_line(img, xb + w, ya, xb + w, yb, black);
        }
    }
    // Points: marker size by ds (larger = finer), colour by M.
    for (const auto& p : pts) {
        const int x = px(p.ms), y = py(p.err.rmse);
        const int r = p.ds <= 0.25 ? 6 : p.ds <= 0.5 ? 5 : p.ds <= 1 ? 4 : 3;
        ImageBufAlgo::render_box(img, x - r, y - r, x + r, y + r, cspan<float>(colourOf(p.m), 3), true);
        if (p.half) ImageBufAlgo::render_box(img, x - r + 2, y - r + 2, x + r - 2, y + r - 2, white, true);
        if (p.pareto) {
            ImageBufAlgo::render_box(img, x - r - 3, y - r - 3, x + r + 3, y + r + 3, black);
            ImageBufAlgo::render_box(img, x - r - 2, y - r - 2, x + r + 2, y + r + 2, black);
        }
    }
    // Labels of the front where they fit: right of the point, else left; skipped when both
    // would overlap a label already placed or leave the plot (the CSV and the table list all).
    std::vector<std::array<int, 4>> placed;
    auto overlaps = [&](int x0, int y0, int x1, int y1) {
        if (x0 < L + 2 || x1 > W - R - 2 || y0 < T + 2 || y1 > H - B - 2) return true;
        for (const auto& b : placed)
            if (x0 < b[2] && b[0] < x1 && y0 < b[3] && b[1] < y1) return true;
        return false;
    };
    for (const GridPoint* p : front) {
        const int x = px(p->ms), y = py(p->err.rmse);
        const std::string text = pointLabel(*p);
        const int tw = int(text.size()) * 7 + 4;
        const int candidates[3][2] = {{x + 10, y - 8}, {x - 10 - tw, y - 8}, {x + 10, y + 18}};
        for (const auto& c : candidates) {
            if (overlaps(c[0], c[1] - 12, c[0] + tw, c[1] + 3)) continue;
            ImageBufAlgo::render_text(img, c[0], c[1], text, 12, font, black);
            placed.push_back({c[0], c[1] - 12, c[0] + tw, c[1] + 3});
            break;
        }
    }
    if (deflt) {
        const float magenta[3] = {0.8f, 0.0f, 0.8f};
        const int x = px(deflt->ms), y = py(deflt->err.rmse);
        for (int k = 9; k <= 11; ++k) ImageBufAlgo::render_box(img, x - k, y - k, x + k, y + k, magenta);
        ImageBufAlgo::render_text(img, x + 6, y + 28, "default (M4 ds0.5 N4)", 13, font, magenta);
    }
    // Legend.
    int ly = T + 10;
    const int lx = W - R + 18;
    ImageBufAlgo::render_text(img, lx, ly, "colour: M", 14, font, black);
    ly += 20;
    for (int i = 0; i < 4; ++i, ly += 20) {
        const int m = 1 << i;
        ImageBufAlgo::render_box(img, lx, ly - 10, lx + 10, ly, cspan<float>(colours[i], 3), true);
        ImageBufAlgo::render_text(img, lx + 18, ly, "M = " + std::to_string(m), 14, font, black);
    }
    ly += 10;
    ImageBufAlgo::render_text(img, lx, ly, "size: ds", 14, font, black);
    ly += 20;
    for (double ds : {0.25, 0.5, 1.0, 2.0}) {
        const int r = ds <= 0.25 ? 6 : ds <= 0.5 ? 5 : ds <= 1 ? 4 : 3;
        ImageBufAlgo::render_box(img, lx + 5 - r, ly - 5 - r, lx + 5 + r, ly - 5 + r, dark, true);
        std::ostringstream s;
        s << "ds = " << ds;
        ImageBufAlgo::render_text(img, lx + 18, ly, s.str(), 14, font, black);
        ly += 20;
    }
    ly += 10;
    ImageBufAlgo::render_box(img, lx - 1, ly - 12, lx + 11, ly, black);
    ImageBufAlgo::render_text(img, lx + 18, ly, "Pareto front", 14, font, black);
    ly += 20;
    ImageBufAlgo::render_box(img, lx, ly - 10, lx + 10, ly, dark, true);
    ImageBufAlgo::render_box(img, lx + 3, ly - 7, lx + 7, ly - 3, white, true);
    ImageBufAlgo::render_text(img, lx + 18, ly, "half-res field", 14, font, black);
    ly += 20;
    ImageBufAlgo::render_text(img, lx, ly, "labels: M, ds, N", 13, font, black);
    ly += 20;
    ImageBufAlgo::render_text(img, lx, ly, "time: median", 13, font, black);
    fs::path p(path);
    if (p.has_parent_path()) fs::create_directories(p.parent_path());
    if (!img.write(path)) throw InputError(path + ": cannot write the plot: " + img.geterror());
}

/// Redraws the plot from a CSV that error mode wrote (one dataset), without rendering.
int replot(const Options& o) {
    std::ifstream f(o.fromCsv);
    if (!f) throw InputError(o.fromCsv + ": cannot read");
    std::string line, name;
    std::getline(f, line);
    std::vector<GridPoint> pts;
    double refMs = 0;
    while (std::getline(f, line)) {
        std::vector<std::string> c;
        std::stringstream ss(line);
        std::string item;
        while (std::getline(ss, item, ',')) c.push_back(item);
        if (c.size() < 12) throw InputError(o.fromCsv + ": malformed row '" + line + "'");
        GridPoint p;
        name = c[0];
        p.m = std::stoi(c[1]);
        p.ds = std::stod(c[2]);
        p.n = std::stoi(c[3]);
        p.half = c[4] == "1";
        p.ms = std::stod(c[5]);
        p.err.rmse = std::stod(c[7]);
        p.err.maxAbs = std::stod(c[8]);
        p.err.ssim = std::stod(c[9]);
        if (p.n == 4 && std::stod(c[11]) > 0) refMs = p.ms / std::stod(c[11]);
        pts.push_back(p);
    }
    if (pts.empty()) throw InputError(o.fromCsv + ": no rows");
    markPareto(pts);
    const GridPoint* deflt = nullptr;
    for (const auto& p : pts)
        if (p.m == 4 && p.n == 4 && p.ds == 0.5 && !p.half) deflt = &p;
    std::ostringstream title;
    title << name << ", " << o.preset << ", " << o.size << "x" << o.size << ": error vs frame time (" << o.contextName
          << ")";
    drawPlot(o.plot, pts, title.str(), refMs, deflt);
    std::printf("plot: %s (from %s)\n", o.plot.c_str(), o.fromCsv.c_str());
    return 0;
}

int Bench::error() {
    HaloPreset preset;
    try {
        preset = builtinPreset(o.preset);
    } catch (const InputError&) {
        preset = readPresetFile(o.preset);
    }
    std::ofstream csv;
    if (!o.csv.empty()) {
        csv = openCsv(o.csv);
        csv << "dataset,M,sample_distance,N,half_resolution,median_ms,fps,rmse,max_abs,ssim,pareto,"
               "time_fraction_of_converged\n";
    }
    std::printf("Error against run time: preset %s (%zu halos), anterior view, %d timed frames a point; "
                "converged reference M = 1, ds = %g at the same N\n",
                o.preset.c_str(), preset.halos.size(), o.repeat, o.refDs);
    for (const std::string& name : o.datasets) {
        const Dataset d = loadDataset(name, o);
        use(d);
        Scene base = baseScene(*d.volume, o.size, 0.5);
        applyPreset(base, preset);
        if (preset.hasShading) base.render.shading = preset.shading;

        std::vector<GridPoint> pts;
        std::vector<Scene> scenes;
        std::vector<Timing> timings;
        std::map<int, double> refMs;
        std::map<int, Image> refImg;
        warmUp(*renderer, base, base.camera);  // the programs do not depend on M, ds or N
        for (int n : o.gridN) {
            Scene r = base;
            r.haloSettings.slicesPerGeneration = 1;
            r.haloSettings.spreadingPasses = n;
            r.render.sampleDistance = o.refDs;
            r.haloSettings.halfResolution = false;
            std::ostringstream label;
            label << "converged M1 ds" << o.refDs << " N" << n;
            const Timing rt = timeFrames(*renderer, r, {base.camera}, true, log, label.str(), false);
            refMs[n] = rt.medianMs;
            refImg[n] = rt.first;
            writeIfAsked(o, d.name + "_converged_N" + std::to_string(n), rt.first);
            for (int half : o.gridHalf)
                for (double ds : o.gridDs)
                    for (int m : o.gridM) {
                        Scene s = base;
                        s.haloSettings.slicesPerGeneration = m;
                        s.haloSettings.spreadingPasses = n;
                        s.haloSettings.halfResolution = half != 0;
                        s.render.sampleDistance = ds;
                        GridPoint p;
                        p.m = m;
                        p.n = n;
                        p.ds = ds;
                        p.half = half != 0;
                        pts.push_back(p);
                        scenes.push_back(s);
                    }
        }
        // Interleaved rounds over the whole grid, as in table1.
        timings.resize(pts.size());
        for (int rep = 0; rep < o.repeat; ++rep)
            for (std::size_t k = 0; k < pts.size(); ++k) {
                const double ms = timeOne(*renderer, scenes[k], base.camera, timings[k], true);
                log("\r  round %d/%d  %-18s %3zu/%zu  %8.1f ms   ", rep + 1, o.repeat, pointLabel(pts[k]).c_str(), k + 1,
                    pts.size(), ms);
            }
        log("\n");
        for (std::size_t k = 0; k < pts.size(); ++k) {
            finish(timings[k]);
            pts[k].ms = timings[k].medianMs;
            pts[k].err = compareImages(timings[k].first, refImg[pts[k].n]);
        }
        markPareto(pts);
        std::vector<GridPoint> sorted = pts;
        std::sort(sorted.begin(), sorted.end(), [](auto& a, auto& b) { return a.ms < b.ms; });
        std::printf("\nconverged references (M = 1, ds = %g):", o.refDs);
        for (auto [n, ms] : refMs) std::printf("  N = %d: %.0f ms", n, ms);
        std::printf("\n%-8s %3s %6s %3s %4s %10s %8s %9s %8s %7s %9s %s\n", "dataset", "M", "ds", "N", "half",
                    "median ms", "fps", "RMSE", "max", "SSIM", "t/t_conv", "Pareto");
        const GridPoint* deflt = nullptr;
        for (const auto& p : pts)
            if (p.m == 4 && p.n == 4 && p.ds == 0.5 && !p.half) deflt = &p;
        for (const auto& p : sorted) {
            const double frac = p.ms / refMs[p.n];
            std::printf("%-8s %3d %6g %3d %4d %10.1f %8.3f %9.5f %8.4f %7.4f %9.3f %s\n", d.name.c_str(), p.m, p.ds, p.n,
                        int(p.half), p.ms, 1000.0 / p.ms, p.err.rmse, p.err.maxAbs, p.err.ssim, frac, p.pareto ? "*" : "");
            if (csv)
                csv << d.name << ',' << p.m << ',' << p.ds << ',' << p.n << ',' << int(p.half) << ',' << fmt("%.3f", p.ms) << ','
                    << fmt("%.4f", 1000.0 / p.ms) << ',' << fmt("%.6f", p.err.rmse) << ',' << fmt("%.6f", p.err.maxAbs)
                    << ',' << fmt("%.6f", p.err.ssim) << ',' << (p.pareto ? 1 : 0) << ',' << fmt("%.4f", frac) << '\n';
        }
        std::printf("Pareto front (time, RMSE):");
        for (const auto& p : sorted)
            if (p.pareto) std::printf("  [%s: %.0f ms, %.4f]", pointLabel(p).c_str(), p.ms, p.err.rmse);
        std::printf("\n");
        if (deflt)
            std::printf("default (M = 4, ds = 0.5, N = 4): RMSE %.4f, max %.3f, SSIM %.4f at %.1f%% of the converged "
                        "image's time (goal: <= 25%%)\n",
                        deflt->err.rmse, deflt->err.maxAbs, deflt->err.ssim, 100.0 * deflt->ms / refMs[4]);
        if (!o.plot.empty()) {
            std::string plotPath = o.plot;
            if (o.datasets.size() > 1) {
                fs::path pp(o.plot);
                plotPath = (pp.parent_path() / (pp.stem().string() + "_" + d.name + pp.extension().string())).string();
            }
            std::ostringstream title;
            title << d.name << ", " << o.preset << ", " << o.size << "x" << o.size << ": error vs frame time ("
                  << o.contextName << ")";
            const double rm = refMs.count(4) ? refMs[4] : refMs.begin()->second;
            drawPlot(plotPath, pts, title.str(), rm, deflt);
            std::printf("plot: %s\n", plotPath.c_str());
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress (stderr) and results in order
    Options o;
    try {
        o = parse(argc, argv);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "halo-bench: %s\n(see halo-bench --help)\n", e.msg.c_str());
        return kUsage;
    }
    Bench b;
    b.o = o;
    b.log.quiet = o.quiet;
    try {
        if (o.mode == "error" && !o.fromCsv.empty()) {
            if (o.plot.empty()) throw UsageError{"--from-csv needs --plot"};
            return replot(o);
        }
        b.start();
        int rc = 0;
        if (o.mode == "table1") rc = b.table1();
        else if (o.mode == "peer") rc = b.peer();
        else rc = b.error();
        std::fflush(stdout);
        return rc;
    } catch (const UsageError& e) {
        std::fprintf(stderr, "halo-bench: %s\n", e.msg.c_str());
        return kUsage;
    } catch (const InputError& e) {
        std::fprintf(stderr, "halo-bench: %s\n", e.what());
        return kInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "halo-bench: %s\n", e.what());
        return kRender;
    }
}
