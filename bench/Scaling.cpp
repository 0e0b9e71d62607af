// halo-bench scaling: the halo frame's share of the reference's frame rate against the volume's
// and the output's size (issue 37: "the share at 384^3 and at 1024^2 is at least the share at
// 192^3, 512^2"), every row in one run, interleaved, so that the shared machine's load falls on
// all rows alike; the ratios within a run are what the table says.
#include "Bench.h"

namespace halo::bench {

namespace {

struct ScalingRow {
    int demo = 0, size = 0;
    std::unique_ptr<Renderer> renderer;  // one a row: its volume textures and targets stay made
    Scene reference;
    std::vector<Scene> halo;  // one a cadence (Options::gridM; 0: paced by depth)
    std::vector<Camera> poses;
};

struct Cell {
    Timing ref;
    std::vector<Timing> halo;
};

std::string cadence(int m) { return m > 0 ? "M " + std::to_string(m) : "paced"; }

// One round: every pose, every row, the reference and each cadence, in that order.
std::vector<Cell> timeRound(std::vector<ScalingRow>& rows, const Options& o, const Log& log, int round) {
    std::vector<Cell> cells(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) cells[k].halo.resize(rows[k].halo.size());
    const std::size_t poses = rows.empty() ? 0 : rows[0].poses.size();
    for (std::size_t i = 0; i < poses; ++i)
        for (std::size_t k = 0; k < rows.size(); ++k) {
            ScalingRow& r = rows[k];
            timeOne(*r.renderer, r.reference, r.poses[i], cells[k].ref, false);
            for (std::size_t c = 0; c < r.halo.size(); ++c) {
                const double ms = timeOne(*r.renderer, r.halo[c], r.poses[i], cells[k].halo[c], false);
                log("\r  round %d  pose %zu/%zu  demo %d^3 %d^2 %-6s %8.1f ms   ", round, i + 1, poses, r.demo, r.size,
                    cadence(o.gridM[c]).c_str(), ms);
            }
        }
    log("\n");
    for (Cell& c : cells) {
        finish(c.ref);
        for (Timing& t : c.halo) finish(t);
    }
    return cells;
}

void printHeader(const Options& o) {
    std::printf("%-6s %-7s %6s", "demo", "output", "slices");
    for (int m : o.gridM) std::printf(" | %-6s %5s %6s %10s %7s", cadence(m).c_str(), "gens", "drawn", "halo ms", "share");
    std::printf(" | %8s\n", "ref ms");
}

// The share: the reference's median frame time over the halo frame's (its frame rate's fraction).
double share(const Timing& ref, const Timing& halo) { return halo.medianMs > 0 ? 100.0 * ref.medianMs / halo.medianMs : 0; }

void printRound(const std::vector<ScalingRow>& rows, const std::vector<Cell>& cells, const Options& o) {
    printHeader(o);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const Cell& c = cells[k];
        std::printf("%-6s %-7s %6.0f", (std::to_string(rows[k].demo) + "^3").c_str(),
                    (std::to_string(rows[k].size) + "^2").c_str(), c.halo.empty() ? 0.0 : c.halo[0].slices);
        for (const Timing& t : c.halo)
            std::printf(" | %-6s %5.0f %5.0f%% %10.1f %6.1f%%", "", t.generations, 100.0 * t.generatedFraction, t.medianMs,
                        share(c.ref, t));
        std::printf(" | %8.1f\n", c.ref.medianMs);
    }
}

// One frame of a row's first cadence, stage by stage (RenderOptions::timeStages).
void printStages(std::vector<ScalingRow>& rows, const Options& o) {
    std::printf("\nstages, %s (one frame, first pose, ms; a wait for the GPU after each stage):\n",
                cadence(o.gridM[0]).c_str());
    std::printf("  %-6s %-7s %8s %8s %8s %10s %8s %8s %8s\n", "demo", "output", "slab", "merge", "gens", "generation",
                "update", "window", "total");
    for (ScalingRow& r : rows) {
        RenderOptions opt;
        opt.timeStages = true;
        Scene s = r.halo[0];
        s.camera = r.poses[0];
        const FrameStats st = r.renderer->render(s, s.width, s.height, opt);
        std::printf("  %-6s %-7s %8.1f %8.1f %8d %10.1f %8.1f %8.1f %8.1f\n", (std::to_string(r.demo) + "^3").c_str(),
                    (std::to_string(r.size) + "^2").c_str(), st.stages.slab, st.stages.merge, st.generations,
                    st.stages.generation, st.stages.update, st.stages.depthWindow, st.stages.total());
    }
}

} // namespace

int Bench::scaling() {
    std::ofstream csv;
    if (!o.csv.empty()) {
        csv = openCsv(o.csv);
        csv << "round,demo,size,cadence,slices,generations,reference_ms,halo_ms,share_percent\n";
    }
    std::printf("scaling: demo phantom, 1 halo, N = %d, ds = %g voxel, %d poses a row (medians), %d round%s, "
                "rows interleaved\n",
                o.n, o.sampleDistance, 3 * o.steps, o.rounds, o.rounds > 1 ? "s" : "");
    std::map<int, std::shared_ptr<Volume>> volumes;
    std::vector<ScalingRow> rows;
    for (const auto& [demo, size] : o.scalingCases) {
        if (!volumes.count(demo)) volumes[demo] = std::make_shared<Volume>(makeDemoVolume(demo));
        ScalingRow r;
        r.demo = demo;
        r.size = size;
        r.renderer = std::make_unique<Renderer>(ctx->loader());
        r.renderer->setVolume(volumes[demo]);
        r.reference = baseScene(*volumes[demo], size, o.sampleDistance);
        if (o.referenceSize >= 0) r.reference.haloSettings.referenceSize = o.referenceSize;
        for (int m : o.gridM) {
            Scene s = r.reference;
            s.halos = haloSet(1);
            setCadence(s, m);
            s.haloSettings.spreadingPasses = o.n;
            r.halo.push_back(s);
        }
        r.poses = rotationPoses(r.reference.camera, o.steps);
        warmUp(*r.renderer, r.reference, r.poses[0]);
        for (const Scene& s : r.halo) warmUp(*r.renderer, s, r.poses[0]);
        log("  demo %d^3 at %d^2 ready\n", demo, size);
        rows.push_back(std::move(r));
    }
    std::vector<std::vector<Cell>> rounds;
    for (int round = 1; round <= o.rounds; ++round) {
        rounds.push_back(timeRound(rows, o, log, round));
        std::printf("\nround %d:\n", round);
        printRound(rows, rounds.back(), o);
        for (std::size_t k = 0; k < rows.size() && csv; ++k)
            for (std::size_t c = 0; c < o.gridM.size(); ++c) {
                const Timing& t = rounds.back()[k].halo[c];
                csv << round << ',' << rows[k].demo << ',' << rows[k].size << ',' << cadence(o.gridM[c]) << ','
                    << t.slices << ',' << t.generations << ',' << fmt("%.1f", rounds.back()[k].ref.medianMs) << ','
                    << fmt("%.1f", t.medianMs) << ',' << fmt("%.2f", share(rounds.back()[k].ref, t)) << '\n';
            }
    }
    if (o.rounds > 1) {  // each cell's median over the rounds: ms, and the share of each round
        std::printf("\nmedians over the %d rounds (share: the median of the rounds' shares):\n", o.rounds);
        printHeader(o);
        for (std::size_t k = 0; k < rows.size(); ++k) {
            std::vector<double> ref;
            for (const auto& r : rounds) ref.push_back(r[k].ref.medianMs);
            std::printf("%-6s %-7s %6.0f", (std::to_string(rows[k].demo) + "^3").c_str(),
                        (std::to_string(rows[k].size) + "^2").c_str(), rounds[0][k].halo.empty() ? 0.0 : rounds[0][k].halo[0].slices);
            for (std::size_t c = 0; c < o.gridM.size(); ++c) {
                std::vector<double> ms, sh;
                for (const auto& r : rounds) ms.push_back(r[k].halo[c].medianMs), sh.push_back(share(r[k].ref, r[k].halo[c]));
                const Timing& t = rounds[0][k].halo[c];
                std::printf(" | %-6s %5.0f %5.0f%% %10.1f %6.1f%%", "", t.generations, 100.0 * t.generatedFraction, median(ms),
                            median(sh));
            }
            std::printf(" | %8.1f\n", median(ref));
        }
    }
    if (o.stages) printStages(rows, o);
    return 0;
}

} // namespace halo::bench
