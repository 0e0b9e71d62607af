// halo-bench table1: the paper's Table 1 as ratios to the reference renderer.
#include "Bench.h"
#include <map>

namespace halo::bench {

struct PaperRow {
    int m;
    double fps, percent;
};
constexpr double kPaperReferenceFps = 29.34;
constexpr PaperRow kPaper[] = {{1, 4.65, 15.85}, {2, 7.72, 26.31}, {4, 10.26, 34.97}, {8, 12.59, 42.91}};

struct Row {
    std::string config;
    int m = 0, halos = 0;
    Scene scene;
    Timing t;
    RenderOptions options;
};

// The rows of Table 1 for one dataset: the reference (with and without early termination), the
// halo renderer at each M with 1 and 4 halos, the same at M = 4 generating the whole field, and
// the studio's preview frame.
std::vector<Row> table1Rows(const Scene& base, const Options& o) {
    std::vector<Row> rows;
    rows.push_back({"reference", 0, 0, base, {}, {}});
    Scene noEt = base;
    noEt.render.earlyTermination = 1.0;
    rows.push_back({"reference_no_early_termination", 0, 0, noEt, {}, {}});
    auto wanted = [&](const char* r) { return std::find(o.table1Rows.begin(), o.table1Rows.end(), r) != o.table1Rows.end(); };
    for (int halos : o.table1Halos)
        for (int m : o.gridM) {
            if (!wanted("halo")) break;
            Scene s = base;
            s.halos = haloSet(halos);
            setCadence(s, m);
            s.haloSettings.spreadingPasses = o.n;
            rows.push_back({m > 0 ? "halo" : "halo_paced", m, halos, s, {}, {}});
        }
    // The same frames at M = 4 generating the whole halo field every time: what limiting the
    // generation to where the seeds changed saves.
    for (int halos : o.table1Halos) {
        if (!wanted("whole")) break;
        Scene s = base;
        s.halos = haloSet(halos);
        setCadence(s, 4);
        s.haloSettings.spreadingPasses = o.n;
        RenderOptions whole;
        whole.fullGeneration = true;
        rows.push_back({"halo_whole_field_generation", 4, halos, s, {}, whole});
    }
    // What the studio renders while the user drags (previewFrame: 1/4 of the view, coarse
    // sample distance, fewer passes), with the reference and with 4 halos at M = 4.
    for (int halos : {0, 4}) {
        if (!wanted("preview")) break;
        Scene s = base;
        s.halos = haloSet(halos);
        setCadence(s, 4);
        s.haloSettings.spreadingPasses = o.n;
        PreviewFrame p = previewFrame(s, o.size, o.size, 4);
        p.scene.width = p.width;
        p.scene.height = p.height;
        rows.push_back({halos ? "preview_halo" : "preview_reference", halos ? 4 : 0, halos, p.scene, {}, {}});
    }
    return rows;
}

void printWhereTheTimeGoes(const std::string& name, const std::vector<Row>& rows, const Options& o) {
    const double refMs = rows[0].t.medianMs;
    const std::string& dname = name;
    // Where the time goes: t(M) = a + b * G over the four M (least squares), G the generations
    // a frame runs. a is the slab work (sampling, shading, seeding every slice, no early
    // termination), b the cost of one generation (gradient + N spreading + update passes).
    std::printf("\nwhere the time goes (%s; fit of median ms = a + b * generations over M):\n", dname.c_str());
    const Row& noEtRow = rows[1];
    for (int halos : o.table1Halos) {
        std::vector<double> x, y;
        for (const Row& r : rows)
            if (r.config == "halo" && r.halos == halos) x.push_back(r.t.generations), y.push_back(r.t.medianMs);
        if (x.size() < 2) continue;  // a fit needs two M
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
    std::map<int, double> m4;  // halos -> median ms at M = 4
    for (const Row& r : rows)
        if (r.config == "halo" && r.m == 4) m4[r.halos] = r.t.medianMs;
    const double m4h1 = m4.count(1) ? m4[1] : 0.0, m4h4 = m4.count(4) ? m4[4] : 0.0;
    if (m4h1 > 0 && m4h4 > 0)
        std::printf("  four halos / one halo at M = 4: %.3fx (goal <= 1.1x)\n", m4h4 / m4h1);
    if (m4h1 > 0)
        std::printf("  one halo at M = 4: %.1f%% of the reference (paper 34.97%%, goal >= 70%%)\n", 100.0 * refMs / m4h1);
    if (m4h4 > 0) std::printf("  four halos at M = 4: %.1f%% of the reference\n", 100.0 * refMs / m4h4);
    for (const auto& [n, ms] : m4)
        if (n > 4 && m4h4 > 0)
            std::printf("  %d halos / four halos at M = 4: %.3fx%s\n", n, ms / m4h4, n == 8 ? " (goal well under 2x)" : "");
    for (const Row& r : rows) {
        if (r.config != "halo_whole_field_generation") continue;
        const double limited = r.halos == 1 ? m4h1 : m4h4;
        std::printf("  %d halo%s at M = 4: whole-field generation %.1f ms, limited to where the seeds changed "
                    "%.1f ms: %.2fx faster\n",
                    r.halos, r.halos > 1 ? "s" : "", r.t.medianMs, limited, r.t.medianMs / limited);
    }
    for (const Row& r : rows)
        if (r.config.rfind("preview", 0) == 0)
            std::printf("  studio preview while dragging (%dx%d, ds %g, N %d), %s: %.1f ms (goal about 150 ms)\n",
                        r.scene.width, r.scene.height, r.scene.render.sampleDistance, r.scene.haloSettings.spreadingPasses,
                        r.halos ? "4 halos at M = 4" : "no halos", r.t.medianMs);
}

// One frame of every halo row, the first pose, timed stage by stage (RenderOptions::timeStages:
// a glFinish after every stage, so the sum is a little over the frame's own time).
void printStages(Renderer& renderer, const std::vector<Row>& rows, const Camera& pose) {
    std::printf("\nstages (one frame, first pose, ms; the frame waits for the GPU after each stage):\n");
    std::printf("  %-29s %2s %5s %8s %8s %8s %10s %8s %8s %8s %8s\n", "config", "M", "halos", "setup", "slab", "merge",
                "generation", "update", "window", "final", "total");
    for (const Row& r : rows) {
        RenderOptions opt = r.options;
        opt.timeStages = true;
        Scene s = r.scene;
        s.camera = pose;
        const StageTimes st = renderer.render(s, s.width, s.height, opt).stages;
        std::printf("  %-29s %2s %5d %8.1f %8.1f %8.1f %10.1f %8.1f %8.1f %8.1f %8.1f\n", r.config.c_str(),
                    r.m ? std::to_string(r.m).c_str() : "-", r.halos, st.setup, st.slab, st.merge, st.generation,
                    st.update, st.depthWindow, st.final, st.total());
    }
}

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
        Scene base = baseScene(*d.volume, o.size, o.sampleDistance);
        if (o.seedSubsteps > 0) base.render.seedSubsteps = o.seedSubsteps;
        if (o.surfaceSubsamples > 0) base.render.surfaceSubsamples = o.surfaceSubsamples;
        if (o.seedCrossings >= 0) base.render.seedCrossings = o.seedCrossings == 1;
        if (o.profileFilter >= 0) base.render.profileFilter = o.profileFilter == 1;
        if (o.referenceSize >= 0) base.haloSettings.referenceSize = o.referenceSize;
        base.render.reconstruction = o.reconstruction;
        const auto poses = rotationPoses(base.camera, o.steps);

        std::vector<Row> rows = table1Rows(base, o);
        // Interleaved: at each pose every configuration renders once, so a change of the shared
        // machine's load during the run falls on all rows alike.
        for (Row& r : rows) warmUp(*renderer, r.scene, poses[0], r.options);
        for (std::size_t i = 0; i < poses.size(); ++i)
            for (std::size_t k = 0; k < rows.size(); ++k) {
                const double ms = timeOne(*renderer, rows[k].scene, poses[i], rows[k].t, !o.images.empty(), rows[k].options);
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
        std::printf("\n%-8s %-31s %2s %5s %7s %6s %5s %6s %5s %5s %5s %6s %10s %17s %8s %8s | %9s %8s\n", "dataset", "config",
                    "M", "halos", "slices", "chunks", "gens", "passes", "slab", "fill", "stop", "drawn", "median ms", "(min - max)", "fps",
                    "% ref", "paper fps", "paper %");
        for (const Row& r : rows) {
            const double fps = 1000.0 / r.t.medianMs, pct = 100.0 * refMs / r.t.medianMs;
            std::string paperFps = "", paperPct = "";
            if (r.config == "reference") paperFps = fmt("%.2f", kPaperReferenceFps), paperPct = "100.00";
            for (const PaperRow& p : kPaper)
                if (r.config == "halo" && r.m == p.m) paperFps = fmt("%.2f", p.fps), paperPct = fmt("%.2f", p.percent);
            const std::string range = "(" + fmt("%.0f", r.t.minMs) + " - " + fmt("%.0f", r.t.maxMs) + ")";
            const std::string drawn = r.halos ? fmt("%.0f%%", 100.0 * r.t.generatedFraction) : "-";
            const std::string slab = fmt("%.0f%%", 100.0 * r.t.slabFraction);
            // The slab passes' fill: the rays' samples over the sample slots of the pixels the
            // chunks drew (M each; paced, the slices), where llvmpipe pays a pixel's program whether it has samples.
            const double slots = r.t.slabFraction * (r.m ? r.t.chunks * r.m : r.t.slices) * double(o.size) * o.size;
            const std::string fill = r.halos && slots > 0 ? fmt("%.0f%%", 100.0 * r.t.raySamples / slots) : "-";
            const std::string stop = r.halos ? fmt("%.0f%%", 100.0 * r.t.terminatedFraction) : "-";
            std::printf("%-8s %-31s %2s %5d %7.0f %6.0f %5.0f %6.0f %5s %5s %5s %6s %10.1f %17s %8.3f %8.2f | %9s %8s\n",
                        d.name.c_str(), r.config.c_str(), r.m ? std::to_string(r.m).c_str() : "-", r.halos, r.t.slices,
                        r.t.chunks, r.t.generations, r.t.passes, slab.c_str(), fill.c_str(), stop.c_str(), drawn.c_str(), r.t.medianMs,
                        range.c_str(), fps, pct, paperFps.c_str(), paperPct.c_str());
            if (csv)
                csv << d.name << ',' << r.config << ',' << (r.m ? std::to_string(r.m) : "") << ',' << r.halos << ','
                    << fmt("%.3f", r.t.medianMs) << ',' << fmt("%.4f", fps) << ',' << fmt("%.2f", pct) << '\n';
        }

        // Each row's CPU time a frame (the process's, all threads: the machine's load moves it by
        // about 10% where it moves wall time by 2x), one line a row for bench/ab.py.
        for (const Row& r : rows)
            std::printf("cpu-ms %s %s %s %d %.1f\n", d.name.c_str(), r.config.c_str(), r.m ? std::to_string(r.m).c_str() : "-",
                        r.halos, r.t.medianCpuMs);
        printWhereTheTimeGoes(d.name, rows, o);
        if (o.stages) printStages(*renderer, rows, poses[0]);
    }
    return 0;
}

} // namespace halo::bench
