// halo-bench error: image error against frame time over a grid of M, ds, N, the halo field's
// resolution, the reconstruction and the surface sub-samples, per scan and template, against
// the converged render (M = 1, ds = --ref-ds); RMSE, max, SSIM and the stripe measure, each
// point's no-halo pair beside it. ErrorReport.cpp prints, writes and recommends; Plot.cpp draws.
#include "ErrorReport.h"
#include "halo/Parameters.h"

#include <atomic>
#include <csignal>
#include <set>
#include <tuple>

namespace halo::bench {

namespace {

// Ctrl+C: the frame under way stops between chunks (RenderOptions::progress) and the points
// measured so far are reported; a second Ctrl+C ends the program at once.
std::atomic<bool> gCancel{false};
extern "C" void onInterrupt(int) {
    if (gCancel.exchange(true)) std::_Exit(130);
}
RenderOptions cancellable() {
    RenderOptions r;
    r.progress = [](double) { return !gCancel.load(); };
    return r;
}

// The scene of a grid point: the template's scene with the point's settings.
Scene pointScene(const Scene& base, const GridPoint& p, const Options& o) {
    Scene s = base;
    if (p.m > 0) {  // M exactly
        s.haloSettings.slicesPerGeneration = p.m;
        s.haloSettings.generations = 0;
    } else if (s.haloSettings.generations <= 0) {  // "depth": paced, at the template's own count if it has one
        s.haloSettings.generations = int(param::kGenerations.def);
    }
    s.haloSettings.spreadingPasses = p.n;
    s.haloSettings.halfResolution = p.half;
    s.render.sampleDistance = p.ds;
    s.render.reconstruction = p.recon;
    s.render.surfaceSubsamples = p.sub;
    if (o.seedSubsteps > 0) s.render.seedSubsteps = o.seedSubsteps;
    return s;
}

// The converged render of a point: M = 1 at --ref-ds, the full-resolution field, the point's N
// and reconstruction, the scene's surface sub-samples (at ds 0.125 they change little).
Scene convergedScene(const Scene& base, int n, Reconstruction recon, const Options& o) {
    GridPoint c;
    c.m = 1, c.n = n, c.ds = o.refDs, c.recon = recon, c.sub = int(param::kSurfaceSubsamples.def);
    return pointScene(base, c, o);
}

// The grid: every combination of the axes, and the scene default (the template's M and N at the
// scene's sample distance, sub-samples and linear reconstruction, which Auto is in a view) added
// when the axes leave it out.
std::vector<GridPoint> makeGrid(const Dataset& d, const std::string& preset, const Scene& base, const Options& o) {
    GridPoint def;
    def.dataset = d.name, def.preset = preset;
    // A scene paces its generations by depth (M 0 on the grid: "depth") unless it says M.
    def.m = base.haloSettings.generations > 0 ? 0 : base.haloSettings.slicesPerGeneration;
    def.n = base.haloSettings.spreadingPasses;
    def.ds = param::kSampleDistance.def, def.half = base.haloSettings.halfResolution;
    def.recon = Reconstruction::Linear, def.sub = int(param::kSurfaceSubsamples.def);
    const std::vector<int> ns = o.gridN.empty() ? std::vector<int>{def.n} : o.gridN;
    const std::vector<int> subs = o.gridSub.empty() ? std::vector<int>{def.sub} : o.gridSub;
    std::vector<GridPoint> pts;
    for (int n : ns)
        for (Reconstruction r : o.gridRecon)
            for (int sub : subs)
                for (int half : o.gridHalf)
                    for (double ds : o.gridDs)
                        for (int m : o.gridM) {
                            GridPoint p = def;
                            p.m = m, p.n = n, p.recon = r, p.sub = sub, p.half = half != 0, p.ds = ds;
                            pts.push_back(p);
                        }
    auto same = [&](const GridPoint& p) {
        return p.m == def.m && p.n == def.n && p.ds == def.ds && p.half == def.half && p.recon == def.recon &&
               p.sub == def.sub;
    };
    bool found = false;
    for (auto& p : pts)
        if (same(p)) p.sceneDefault = found = true;
    if (!found) {
        def.sceneDefault = true;
        pts.push_back(def);
    }
    return pts;
}

using RefKey = std::pair<int, int>;  // N, reconstruction
RefKey refKey(const GridPoint& p) { return {p.n, int(p.recon)}; }
using FloorKey = std::tuple<double, int, int>;  // ds, reconstruction, sub-samples
FloorKey floorKey(const GridPoint& p) { return {p.ds, int(p.recon), p.sub}; }

// The converged renders (timed once, for the time axis) and the no-halo pairs of the grid.
struct References {
    std::map<RefKey, Image> image;
    std::map<RefKey, double> ms;
    std::map<FloorKey, ImageDifference> floor;
};

References renderReferences(Renderer& r, const std::string& prefix, const Scene& base, const std::vector<GridPoint>& pts,
                            const Options& o, const Log& log, bool cpu) {
    References refs;
    std::set<RefKey> keys;
    std::set<FloorKey> floors;
    for (const auto& p : pts) keys.insert(refKey(p)), floors.insert(floorKey(p));
    for (const RefKey& k : keys) {
        const Scene s = convergedScene(base, k.first, Reconstruction(k.second), o);
        std::ostringstream label;
        label << "converged M1 ds" << o.refDs << " N" << k.first << " " << reconstructionName(Reconstruction(k.second));
        Timing t;
        warmUp(r, s, s.camera);  // the first frame of a program compiles it (and uploads the volume)
        const double ms = timeOne(r, s, s.camera, t, true, cancellable());
        log("  %-40s %8.1f ms (CPU %.1f ms)\n", label.str().c_str(), ms, t.cpuMs.back());
        refs.ms[k] = cpu ? t.cpuMs.back() : ms;
        refs.image[k] = t.first;
        writeIfAsked(o, prefix + "_converged_N" + std::to_string(k.first) + "_" + reconstructionName(Reconstruction(k.second)),
                     t.first);
    }
    // Without halos M, N and the field's resolution do nothing: one pair per ds, reconstruction
    // and sub-samples, against the converged render of the reconstruction.
    std::map<int, Image> plainConverged;
    for (const FloorKey& k : floors) {
        GridPoint p;
        std::tie(p.ds, std::ignore, p.sub) = k;
        p.recon = Reconstruction(std::get<1>(k));
        p.m = 4, p.n = 0;
        Scene s = pointScene(base, p, o);
        s.halos.clear();
        if (!plainConverged.count(int(p.recon))) {
            Scene c = convergedScene(base, 0, p.recon, o);
            c.halos.clear();
            r.render(c, c.width, c.height, cancellable());
            plainConverged[int(p.recon)] = r.readImage();
        }
        r.render(s, s.width, s.height, cancellable());
        refs.floor[k] = compareImages(r.readImage(), plainConverged[int(p.recon)]);
    }
    log("  %zu no-halo pairs rendered\n", floors.size());
    return refs;
}

// Interleaved rounds over the whole grid, as in table1, with progress and the time left.
// Returns false when cancelled (the points keep the frames measured so far).
bool timeGrid(Renderer& r, const std::vector<Scene>& scenes, const std::vector<GridPoint>& pts,
              std::vector<Timing>& timings, const Options& o, const Log& log) {
    timings.assign(pts.size(), Timing{});
    std::set<std::string> warmed;  // the programs differ by reconstruction, sub-samples, field
    for (std::size_t k = 0; k < pts.size(); ++k) {
        std::ostringstream key;
        key << int(pts[k].recon) << ' ' << pts[k].sub << ' ' << pts[k].half;
        if (warmed.insert(key.str()).second) warmUp(r, scenes[k], scenes[k].camera);
    }
    const auto start = std::chrono::steady_clock::now();
    const std::size_t total = pts.size() * std::size_t(o.repeat);
    std::size_t done = 0;
    try {
        for (int rep = 0; rep < o.repeat; ++rep)
            for (std::size_t k = 0; k < pts.size(); ++k) {
                const double ms = timeOne(r, scenes[k], scenes[k].camera, timings[k], true, cancellable());
                ++done;
                const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                log("\r  round %d/%d  %-28s %3zu/%zu  %8.1f ms  (%.0f s left; Ctrl+C stops and reports)   ", rep + 1,
                    o.repeat, pointLabel(pts[k]).c_str(), k + 1, pts.size(), ms, spent / double(done) * double(total - done));
            }
    } catch (const Cancelled&) {
        log("\n  cancelled after %zu of %zu frames\n", done, total);
        return false;
    }
    log("\n");
    return true;
}

} // namespace

int Bench::error() {
    gCancel = false;
    std::signal(SIGINT, onInterrupt);
    std::vector<std::pair<std::string, HaloPreset>> presets;
    for (const auto& name : o.presets) presets.emplace_back(name, loadPreset(name));
    // On a software renderer the frames' CPU time is the work, and the load of a shared machine
    // inflates it far less than the wall time (which is still in the CSV).
    const bool cpu = o.cost == "cpu" || (o.cost == "auto" && renderer->glInfo().find("llvmpipe") != std::string::npos);
    Options ro = o;
    ro.cost = cpu ? "cpu" : "wall";
    ErrorReport report(ro);
    std::printf("time: %s\n", cpu ? "the frame's CPU time (all the process's threads; llvmpipe)" : "wall time (FrameStats)");
    std::printf("Error against run time: %zu template(s), anterior view, %d timed frames a point; converged render "
                "M = 1, ds = %g at the same N and reconstruction\n",
                presets.size(), o.repeat, o.refDs);
    for (const std::string& name : o.datasets) {
        const Dataset d = loadDataset(name, o);
        use(d);
        for (const auto& [pname, preset] : presets) {
            Scene base = baseScene(*d.volume, o.size, param::kSampleDistance.def, d.orientation);
            applyPreset(base, preset);
            std::vector<GridPoint> pts = makeGrid(d, pname, base, o);
            std::printf("\n%s, %s: %zu settings\n", d.name.c_str(), pname.c_str(), pts.size());
            std::vector<Scene> scenes;
            for (const auto& p : pts) scenes.push_back(pointScene(base, p, o));
            References refs;
            try {
                refs = renderReferences(*renderer, d.name + "_" + pname, base, pts, o, log, cpu);
            } catch (const Cancelled&) {
                std::printf("cancelled before any setting was timed\n");
                return 130;
            }
            std::vector<Timing> timings;
            const bool complete = timeGrid(*renderer, scenes, pts, timings, o, log);
            std::vector<GridPoint> measured;
            for (std::size_t k = 0; k < pts.size(); ++k) {
                if (timings[k].ms.empty()) continue;
                finish(timings[k]);
                GridPoint p = pts[k];
                p.wallMs = timings[k].medianMs, p.cpuMs = timings[k].medianCpuMs;
                p.ms = cpu ? p.cpuMs : p.wallMs;
                p.slices = timings[k].slices, p.generations = timings[k].generations;
                p.err = compareImages(timings[k].first, refs.image.at(refKey(p)));
                p.convergedMs = refs.ms.at(refKey(p));
                const ImageDifference& fl = refs.floor.at(floorKey(p));
                p.floorRmse = fl.rmse, p.floorStripe = fl.stripe;
                std::string file = d.name + "_" + pname + "_" + pointLabel(p);
                std::replace(file.begin(), file.end(), ' ', '_');
                writeIfAsked(o, file, timings[k].first);
                measured.push_back(p);
            }
            report.add(d.name, pname, std::move(measured));
            if (!complete) break;
        }
        if (gCancel) break;
    }
    report.finish();
    return gCancel ? 130 : 0;
}

} // namespace halo::bench
