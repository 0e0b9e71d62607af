// halo-bench's command line.
#include "Bench.h"
#include "halo/Parameters.h"

namespace halo::bench {

const char* const kHelp = R"(halo-bench: benchmarks of the halo renderer.

Usage:
  halo-bench table1 [options]   reference vs halo renderer at M = 1,2,4,8 (N = 4), 1 and 4 halos
  halo-bench peer   [options]   our reference renderer vs VTK's GPU ray-cast mapper, same run
  halo-bench error  [options]   error (RMSE, stripe measure) against run time over a grid of
                                settings per scan and template; CSV, tables, Pareto plots,
                                the draft and final recommendation
  halo-bench edit   [options]   edits replayed through the studio's preview: latency a step
  halo-bench scaling [options]  one halo's share of the reference against demo and output
                                size, every row in one run, interleaved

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
  --surface-subsamples N  sub-samples of each opaque surface segment (default 1, as the paper's
                    renderer; error: a list, a grid axis)
  --seed-crossings 0|1  seeds at the contour crossings between slices off or on (default: the
                    scene's, on)
  --profile-filter 0|1  the profile filter off or on (default: the scene's, on)
  --reference-size PX  the size halo widths are set at (default: the scene's, 512; a frame
                    larger gets a scaled field: bench/README.md, "Pixels")
  --reconstruction R  linear, cubic-slices or smooth (default: the scene's, auto: linear in a frame;
                    error: a list, a grid axis)
  --stages          also time one frame of every halo row stage by stage (waits for the GPU
                    after each stage) and print where its time goes
peer:
  --rounds R        alternate ours/VTK R times (default 2), medians over all frames
  --python EXE      Python with VTK (default /usr/bin/python3)
  --xvfb CMD        wrapper giving VTK an X display (default "xvfb-run -a"; "" for none)
  --peer-script F   default <source>/bench/vtk_peer.py
  --work-dir DIR    where the volume and frame list for VTK go (default: a temp folder)
error:
  --dataset LIST    demo (default), cthead (oriented LPI) or volume files
  --preset LIST     templates (built-in names or preset files; default depth-and-contour)
  --M LIST          default 2,4,8 ("depth": paced by depth)
  --ds LIST         default 0.25,0.5,1
  --N LIST          default: each template's own N
  --half-res LIST   halo field at full (0) and/or half (1) resolution; default 0,1
  --reconstruction LIST  linear, cubic-slices and/or smooth; default linear,cubic-slices
  --surface-subsamples LIST  default: the scene's (4)
  --ref-ds DS       sample distance of the converged render (default 0.125; M = 1)
  --repeat R        timed frames per setting (default 2)
  --plot FILE.png   RMSE vs time, and FILE_stripe.png: stripe measure vs time, with the Pareto
                    fronts, the scene default, the no-halo floor and the final bound; with more
                    than one scan or template, FILE_<scan>_<template>.png
  --recommend       print the cheapest settings within the final and draft bounds, per scan and
                    template and for all templates of a scan (bench/README.md, "Draft and final")
  --recommend-json FILE  write them as JSON
  --cost KIND       what time ranks the fronts and the recommendation: wall, cpu (the frame's CPU
                    time, all threads) or auto (default: cpu on llvmpipe, where it is the work and
                    the load of a shared machine inflates it far less; both are in the CSV)
  --from-csv FILE   no rendering: the tables, --plot and --recommend again from a CSV this mode wrote
  Ctrl+C stops after the frame under way and reports the settings measured so far.
scaling (the demo phantom; --N, --M, --steps, --sample-distance, --reference-size, --stages,
         --csv as table1):
  --cases LIST      rows DEMOxSIZE: demo N^3 at SIZE^2 (default 96x512,192x512,384x512,
                    192x256,192x1024)
  --M LIST          the halo columns' cadences (default depth: the scenes' default, paced)
  --rounds R        the whole interleaved sweep R times (default 2): a table a round, then each
                    cell's median over the rounds
edit (default dataset cthead):
  --view WxH        the studio's view (default 1000x800); the preview is a quarter of it
  --preset NAME     the template edited (default dark-depth-halo)
  --warm 0|1|2      after the first frames, compile nothing (0), the programs one edit away (1),
                    those and every built-in template's (2, default; as the studio does)
  --rounds R        replay each edit R times (default 2); the worst step is the median of the
                    rounds' worst
  --stages          time every step stage by stage; print the median and the worst step's
  --steps-csv FILE  every step: wall and CPU ms, programs, chunks, generations, passes, stages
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
    if (argc < 2) throw UsageError{"no mode given (table1, scaling, peer, error or edit)"};
    o.mode = argv[1];
    if (o.mode == "--help" || o.mode == "-h") {
        std::cout << kHelp;
        std::exit(0);
    }
    if (o.mode != "table1" && o.mode != "scaling" && o.mode != "peer" && o.mode != "error" && o.mode != "edit")
        throw UsageError{"unknown mode '" + o.mode + "' (table1, scaling, peer, error or edit)"};
    auto value = [&](int& i, const char* flag) -> std::string {
        if (i + 1 >= argc) throw UsageError{std::string(flag) + " needs a value"};
        return argv[++i];
    };
    bool mGiven = false, dsGiven = false;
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
            mGiven = true;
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
        } else if (f == "--surface-subsamples" && o.mode == "error") {
            o.gridSub.clear();
            for (const auto& v : splitList(value(i, "--surface-subsamples")))
                o.gridSub.push_back(toInt(v, "--surface-subsamples", 1, halo::kMaxSurfaceSubsamples));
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
        } else if (f == "--reconstruction" && o.mode == "error") {
            o.gridRecon.clear();
            for (const auto& v : splitList(value(i, "--reconstruction"))) {
                Reconstruction r;
                if (!parseReconstruction(v, r) || r == Reconstruction::Auto)
                    throw UsageError{"--reconstruction: linear, cubic-slices or smooth, got '" + v + "'"};
                o.gridRecon.push_back(r);
            }
        } else if (f == "--reconstruction") {
            const std::string v = value(i, "--reconstruction");
            if (!parseReconstruction(v, o.reconstruction)) throw UsageError{"--reconstruction: auto, linear, cubic-slices or smooth, got '" + v + "'"};
        } else if (f == "--stages") {
            o.stages = true;
        } else if (f == "--ds") {
            dsGiven = true;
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
        else if (f == "--preset") o.presets = splitList(value(i, "--preset")), o.presetGiven = true;
        else if (f == "--steps-csv") o.stepsCsv = value(i, "--steps-csv");
        else if (f == "--warm") o.warm = toInt(value(i, "--warm"), "--warm", 0, 2);
        else if (f == "--view") {
            const std::string v = value(i, "--view");
            const auto x = v.find('x');
            if (x == std::string::npos) throw UsageError{"--view wants WxH, got '" + v + "'"};
            o.viewWidth = toInt(v.substr(0, x), "--view", 16, 16384);
            o.viewHeight = toInt(v.substr(x + 1), "--view", 16, 16384);
        }
        else if (f == "--cases") {
            o.scalingCases.clear();
            for (const auto& c : splitList(value(i, "--cases"))) {
                const auto x = c.find('x');
                if (x == std::string::npos) throw UsageError{"--cases wants DEMOxSIZE items (96x512), got '" + c + "'"};
                o.scalingCases.emplace_back(toInt(c.substr(0, x), "--cases (demo size)", 8, 1024),
                                            toInt(c.substr(x + 1), "--cases (output size)", 1, 16384));
            }
        }
        else if (f == "--recommend") o.recommend = true;
        else if (f == "--cost") {
            o.cost = value(i, "--cost");
            if (o.cost != "auto" && o.cost != "wall" && o.cost != "cpu")
                throw UsageError{"--cost wants wall, cpu or auto, got '" + o.cost + "'"};
        }
        else if (f == "--recommend-json") o.recommendJson = value(i, "--recommend-json");
        else throw UsageError{"unknown option '" + f + "'"};
    }
    // The error grid's own defaults, so that a run on two shared cores takes minutes: M = 1
    // frames cost 2 to 4 times M = 4's (--M 1,2,4,8 --ds 0.25,0.5,1,2 is the grid before).
    if (o.mode == "error" && !mGiven) o.gridM = {2, 4, 8};
    if (o.mode == "error" && !dsGiven) o.gridDs = {0.25, 0.5, 1};
    if (o.mode == "scaling" && !mGiven) o.gridM = {0};  // the scenes' default cadence
    if (o.mode == "scaling" && (o.gridM.empty() || o.scalingCases.empty()))
        throw UsageError{"--M and --cases need at least one value each"};
    if ((o.mode == "error" || o.mode == "edit") && o.presets.empty()) throw UsageError{"--preset needs at least one template"};
    if (o.datasets.empty()) o.datasets = o.mode == "error"  ? std::vector<std::string>{"demo"}
                                         : o.mode == "edit" ? std::vector<std::string>{"cthead"}
                                                            : std::vector<std::string>{"cthead", "demo"};
    if (o.mode == "table1" && (o.gridM.empty() || o.table1Halos.empty()))
        throw UsageError{"--M and --halos need at least one value each"};
    if (o.mode == "error" && (o.gridM.empty() || o.gridDs.empty() || o.gridHalf.empty() || o.gridRecon.empty()))
        throw UsageError{"--M, --ds, --half-res and --reconstruction need at least one value each"};
    return o;
}

} // namespace halo::bench
