// halo-bench's command line.
#include "Bench.h"
#include "halo/Parameters.h"

namespace halo::bench {

const char* const kHelp = R"(halo-bench: benchmarks of the halo renderer.

Usage:
  halo-bench table1 [options]   reference vs halo renderer at M = 1,2,4,8 (N = 4), 1 and 4 halos
  halo-bench peer   [options]   our reference renderer vs VTK's GPU ray-cast mapper, same run
  halo-bench error  [options]   error against run time over M, ds, N; CSV, table, Pareto plot
  halo-bench edit   [options]   edits replayed through the studio's preview: latency a step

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
  --M LIST          M of the halo rows (default 1,2,4,8); "depth": the scenes' default cadence,
                    generations paced by depth (row halo_paced)
  --halos LIST      halo counts of the halo rows, 1 to 16 (default 1,4)
  --rows LIST       which rows besides the reference: halo, whole (whole-field generation at
                    M = 4), preview (the studio's drag preview); default halo,whole,preview
  --seed-substeps N seed samples per slice (default 1, as the paper's renderer)
  --surface-subsamples N  sub-samples of each opaque surface segment (default 1, as the paper's renderer)
  --seed-crossings 0|1  seeds at the contour crossings between slices off or on (default: the
                    scene's, on)
  --profile-filter 0|1  the profile filter off or on (default: the scene's, on)
  --reference-size PX  the size halo widths are set at (default: the scene's, 512; a frame
                    larger gets a scaled field, generated whole: bench/README.md, "Pixels")
  --reconstruction R  linear or cubic-slices (default: the scene's, auto: linear in a frame)
  --stages          also time one frame of every halo row stage by stage (waits for the GPU
                    after each stage) and print where its time goes
peer:
  --rounds R        alternate ours/VTK R times (default 2), medians over all frames
  --python EXE      Python with VTK (default /usr/bin/python3)
  --xvfb CMD        wrapper giving VTK an X display (default "xvfb-run -a"; "" for none)
  --peer-script F   default <source>/bench/vtk_peer.py
  --work-dir DIR    where the volume and frame list for VTK go (default: a temp folder)
error:
  --M LIST          default 1,2,4,8 ("depth": paced by depth)
  --ds LIST         default 0.25,0.5,1,2
  --N LIST          default 2,3,4,5
  --half-res LIST   halo field at full (0) and/or half (1) resolution; default 0,1
  --ref-ds DS       sample distance of the converged reference (default 0.125; M = 1)
  --repeat R        timed frames per configuration (default 3)
  --preset NAME     halo preset (default depth-and-contour)
  --plot FILE.png   the error-vs-time plot with the Pareto front
  --from-csv FILE   no rendering: redraw --plot from a CSV this mode wrote
edit (default dataset cthead):
  --view WxH        the studio's view (default 1000x800); the preview is a quarter of it
  --preset NAME     the template edited (default dark-depth-halo)
  --warm 0|1        compile the programs one edit away before the first frame (default 1)
)";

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
    if (argc < 2) throw UsageError{"no mode given (table1, peer, error or edit)"};
    o.mode = argv[1];
    if (o.mode == "--help" || o.mode == "-h") {
        std::cout << kHelp;
        std::exit(0);
    }
    if (o.mode != "table1" && o.mode != "peer" && o.mode != "error" && o.mode != "edit")
        throw UsageError{"unknown mode '" + o.mode + "' (table1, peer, error or edit)"};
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
        else if (f == "--N" && o.mode != "error") o.n = toInt(value(i, "--N"), "--N", 0, int(halo::param::kSpreadingPasses.hi));
        else if (f == "--rounds") o.rounds = toInt(value(i, "--rounds"), "--rounds", 1, 100);
        else if (f == "--python") o.python = value(i, "--python");
        else if (f == "--xvfb") o.xvfb = value(i, "--xvfb");
        else if (f == "--peer-script") o.peerScript = value(i, "--peer-script");
        else if (f == "--M") {
            o.gridM.clear();
            for (const auto& s : splitList(value(i, "--M"))) o.gridM.push_back(s == "depth" ? 0 : toInt(s, "--M", 1, 4096));
        } else if (f == "--halos") {
            o.table1Halos.clear();
            for (const auto& s : splitList(value(i, "--halos"))) o.table1Halos.push_back(toInt(s, "--halos", 1, kMaxHalos));
        } else if (f == "--rows") {
            o.table1Rows = splitList(value(i, "--rows"));
            for (const auto& r : o.table1Rows)
                if (r != "halo" && r != "whole" && r != "preview")
                    throw UsageError{"--rows wants halo, whole or preview, got '" + r + "'"};
        } else if (f == "--surface-subsamples") {
            o.surfaceSubsamples = toInt(value(i, "--surface-subsamples"), "--surface-subsamples", 1, halo::kMaxSurfaceSubsamples);
        } else if (f == "--seed-substeps") {
            o.seedSubsteps = toInt(value(i, "--seed-substeps"), "--seed-substeps", 1, 16);
        } else if (f == "--seed-crossings") {
            o.seedCrossings = toInt(value(i, "--seed-crossings"), "--seed-crossings", 0, 1);
        } else if (f == "--profile-filter") {
            o.profileFilter = toInt(value(i, "--profile-filter"), "--profile-filter", 0, 1);
        } else if (f == "--reference-size") {
            o.referenceSize = toInt(value(i, "--reference-size"), "--reference-size", 0, int(halo::param::kReferenceSize.hi));
        } else if (f == "--reconstruction") {
            const std::string v = value(i, "--reconstruction");
            if (!parseReconstruction(v, o.reconstruction)) throw UsageError{"--reconstruction: auto, linear or cubic-slices, got '" + v + "'"};
        } else if (f == "--stages") {
            o.stages = true;
        } else if (f == "--ds") {
            o.gridDs.clear();
            for (const auto& s : splitList(value(i, "--ds"))) o.gridDs.push_back(toDouble(s, "--ds"));
        } else if (f == "--N") {
            o.gridN.clear();
            for (const auto& s : splitList(value(i, "--N"))) o.gridN.push_back(toInt(s, "--N", 0, int(halo::param::kSpreadingPasses.hi)));
        } else if (f == "--half-res") {
            o.gridHalf.clear();
            for (const auto& s : splitList(value(i, "--half-res"))) o.gridHalf.push_back(toInt(s, "--half-res", 0, 1));
        } else if (f == "--ref-ds") o.refDs = toDouble(value(i, "--ref-ds"), "--ref-ds");
        else if (f == "--repeat") o.repeat = toInt(value(i, "--repeat"), "--repeat", 1, 1000);
        else if (f == "--preset") o.preset = value(i, "--preset"), o.presetGiven = true;
        else if (f == "--warm") o.warm = toInt(value(i, "--warm"), "--warm", 0, 1) == 1;
        else if (f == "--view") {
            const std::string v = value(i, "--view");
            const auto x = v.find('x');
            if (x == std::string::npos) throw UsageError{"--view wants WxH, got '" + v + "'"};
            o.viewWidth = toInt(v.substr(0, x), "--view", 16, 16384);
            o.viewHeight = toInt(v.substr(x + 1), "--view", 16, 16384);
        }
        else throw UsageError{"unknown option '" + f + "'"};
    }
    if (o.datasets.empty()) o.datasets = o.mode == "error"  ? std::vector<std::string>{"demo"}
                                         : o.mode == "edit" ? std::vector<std::string>{"cthead"}
                                                            : std::vector<std::string>{"cthead", "demo"};
    if (o.mode == "table1" && (o.gridM.empty() || o.table1Halos.empty()))
        throw UsageError{"--M and --halos need at least one value each"};
    if (o.mode == "error" && (o.gridM.empty() || o.gridDs.empty() || o.gridN.empty() || o.gridHalf.empty()))
        throw UsageError{"--M, --ds, --N and --half-res need at least one value each"};
    return o;
}

} // namespace halo::bench
