// halo-bench error: image error against frame time over a grid of M, ds and N, with the
// Pareto front (Plot.cpp draws it).
#include "Bench.h"
#include "Plot.h"

namespace halo::bench {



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
            setCadence(r, 1);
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
                        setCadence(s, m);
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

} // namespace halo::bench
