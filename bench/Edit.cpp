// halo-bench edit: edits replayed through the studio's preview path (previewFrame at 1/4 of the
// view, what HaloView renders while the user drags), one preview frame a step, timed with
// FrameStats::milliseconds and the process's CPU time, with the programs compiled after the
// scene's first frames counted (FrameStats::programs). See bench/README.md, "Edit latency".
#include "Bench.h"

#include "halo/WarmPrograms.h"

#include <functional>

namespace halo::bench {

namespace {

struct Edit {
    std::string name;
    std::vector<std::function<void(Scene&)>> steps;  // each changes the scene for one preview
};

// The edits: beta dragged from 1 to 64 in 64 steps (mostly between whole numbers, as a drag
// gives, and ending on one), the spread from 0.85 to 0.35 in 32, the first halo's type switched
// and back, and three templates applied and the first again.
std::vector<Edit> edits(const std::string& preset) {
    std::vector<Edit> all;
    Edit beta{"beta drag 1 -> 64", {}};
    for (int k = 1; k <= 64; ++k) beta.steps.push_back([k](Scene& s) { s.halos[0].beta = 1.0 + 63.0 * k / 64.0; });
    all.push_back(beta);
    Edit spread{"spread drag 0.85 -> 0.35", {}};
    for (int k = 1; k <= 32; ++k) spread.steps.push_back([k](Scene& s) { s.halos[0].spread = 0.85 - 0.5 * k / 32.0; });
    all.push_back(spread);
    Edit type{"type switch", {}};
    for (int k = 0; k < 2; ++k)
        type.steps.push_back([](Scene& s) {
            s.halos[0].type = s.halos[0].type == HaloType::Emissive ? HaloType::Occlusive : HaloType::Emissive;
        });
    all.push_back(type);
    Edit tmpl{"template change", {}};
    for (const std::string name : {"depth-and-contour", "cyan-glow", "white-contour", preset.c_str()})
        tmpl.steps.push_back([name](Scene& s) {
            const int ref = s.haloSettings.referenceSize;
            applyPreset(s, builtinPreset(name));
            s.haloSettings.referenceSize = ref;
        });
    all.push_back(tmpl);
    return all;
}

double cpuNowMs() {
    timespec c{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c);
    return 1e3 * double(c.tv_sec) + 1e-6 * double(c.tv_nsec);
}

} // namespace

namespace {

// What a run of one edit's steps measured, over all rounds.
struct EditResult {
    std::vector<double> ms, cpuMs, worsts;  // every step; each round's worst step
    std::vector<StageTimes> stages;         // every step's (with --stages)
    double worstCpuMs = 0;                  // the CPU time of the worst step of all
    int compiled = 0;
};

void printStages(const char* label, const StageTimes& t) {
    std::printf("    %-14s slab %6.1f  generation %6.1f  update %6.1f  merge %5.1f  depth window %5.1f  setup %5.1f  final %5.1f ms\n",
                label, t.slab, t.generation, t.update, t.merge, t.depthWindow, t.setup, t.final);
}

// The median of each stage over the steps.
StageTimes medianStages(const std::vector<StageTimes>& all) {
    StageTimes m;
    for (double StageTimes::*f : {&StageTimes::setup, &StageTimes::slab, &StageTimes::merge, &StageTimes::generation,
                                  &StageTimes::update, &StageTimes::depthWindow, &StageTimes::final}) {
        std::vector<double> v;
        for (const StageTimes& t : all) v.push_back(t.*f);
        m.*f = median(v);
    }
    return m;
}

// The scene's warm-up after its first frames, as RenderService::warmIdle runs it after each
// (WarmPrograms.h): its time, its frames, the programs so far and the longest it ran between
// two yields (where the studio's warm-up stops for a frame asked for).
struct Warm {
    double ms = 0, longest = 0;
    std::size_t frames = 0;
    int programs = 0;
};
Warm warmScene(Renderer& r, const PreviewFrame& preview, const Scene& s, bool templates) {
    using Clock = std::chrono::steady_clock;
    Warm w;
    auto last = Clock::now();
    auto gap = [&] {
        const auto now = Clock::now();
        w.longest = std::max(w.longest, std::chrono::duration<double, std::milli>(now - last).count());
        last = now;
    };
    std::vector<std::vector<std::string>> frames;
    WarmOptions wo;
    wo.features = &frames;
    wo.templates = templates;
    wo.stop = [&] {
        gap();
        return false;
    };
    const auto w0 = Clock::now();
    warmPrograms(r, preview.scene, preview.width, preview.height, wo);
    w.programs = warmPrograms(r, s, s.width, s.height, wo);
    gap();
    w.ms = std::chrono::duration<double, std::milli>(Clock::now() - w0).count();
    w.frames = frames.size();
    return w;
}

void stepRow(std::ofstream& out, const std::string& dataset, const std::string& edit, int round, std::size_t step,
             const FrameStats& f, double cpu) {
    const StageTimes& t = f.stages;
    out << dataset << ',' << edit << ',' << round << ',' << step << ',' << fmt("%.3f", f.milliseconds) << ','
        << fmt("%.3f", cpu) << ',' << f.programs << ',' << f.chunks << ',' << f.generations << ',' << f.skippedGenerations
        << ',' << f.passes << ',' << fmt("%.4f", f.slabFraction) << ',' << fmt("%.4f", f.generatedFraction) << ','
        << fmt("%.3f", t.setup) << ',' << fmt("%.3f", t.slab) << ',' << fmt("%.3f", t.merge) << ','
        << fmt("%.3f", t.generation) << ',' << fmt("%.3f", t.update) << ',' << fmt("%.3f", t.depthWindow) << ','
        << fmt("%.3f", t.final) << '\n';
}

} // namespace

int Bench::edit() {
    std::ofstream csv, steps;
    if (!o.csv.empty()) {
        csv = openCsv(o.csv);
        csv << "dataset,edit,steps,median_ms,worst_ms,programs_compiled,rounds,worst_max_ms,cpu_median_ms,worst_cpu_ms\n";
    }
    if (!o.stepsCsv.empty()) {
        steps = openCsv(o.stepsCsv);
        steps << "dataset,edit,round,step,ms,cpu_ms,programs,chunks,generations,skipped,passes,slab_fraction,"
                 "generated_fraction,setup,slab,merge,generation,update,depth_window,final\n";
    }
    const std::string preset = o.presetGiven ? o.presets.front() : "dark-depth-halo";
    RenderOptions ro;
    ro.timeStages = o.stages;
    for (const std::string& name : o.datasets) {
        const Dataset d = loadDataset(name, o);
        use(d);
        Scene s = baseScene(*d.volume, o.viewWidth, o.sampleDistance);
        s.width = o.viewWidth;
        s.height = o.viewHeight;
        s.render.surfaceSubsamples = RenderSettings{}.surfaceSubsamples;  // the studio's default scene
        applyPreset(s, builtinPreset(preset));
        s.halos.at(0).beta = 1.0;  // where the drag starts
        s.halos[0].alpha = 1.0;
        const PreviewFrame first = previewFrame(s, s.width, s.height, 4);
        std::printf("view %dx%d, preview %dx%d (1/4, ds %g), template %s, %d round(s), warmed after the first frames: %s\n",
                    s.width, s.height, first.width, first.height, first.scene.render.sampleDistance, preset.c_str(),
                    o.rounds, o.warm == 2 ? "one edit away and every template" : o.warm ? "one edit away" : "no");
        // The scene loads: its first preview and its first full frame, as the studio shows them,
        // then (as RenderService::warmIdle after each) the programs one edit away and every
        // built-in template's at both sizes (WarmPrograms.h), frame by frame.
        const FrameStats p0 = renderer->render(first.scene, first.width, first.height);
        const FrameStats f0 = renderer->render(s, s.width, s.height);
        const Warm w = o.warm ? warmScene(*renderer, first, s, o.warm == 2) : Warm{0, 0, 0, f0.programs};
        std::printf("scene load: first preview %.1f ms, first full frame %.1f ms (%d programs); warm-up %.0f ms, %zu frames, "
                    "%d programs more, at most %.0f ms between two yields\n",
                    p0.milliseconds, f0.milliseconds, f0.programs, w.ms, w.frames, w.programs - f0.programs, w.longest);
        if (o.warm) {  // what the studio spends again on a new scene state with nothing left to compile
            const Warm again = warmScene(*renderer, first, s, o.warm == 2);
            std::printf("the warm-up again, nothing to compile: %.0f ms (%d programs compiled)\n", again.ms,
                        again.programs - w.programs);
        }
        std::printf("\n%-26s %6s %10s %10s %10s %10s %10s %10s\n", "edit", "steps", "median ms", "worst ms", "worst of all",
                    "CPU ms", "worst CPU", "compiled");
        int programs = w.programs;
        const Scene start = s;
        for (const Edit& e : edits(preset)) {
            EditResult r;
            double worstAll = 0;
            for (int round = 0; round < o.rounds; ++round) {
                double worst = 0;
                for (std::size_t k = 0; k < e.steps.size(); ++k) {
                    e.steps[k](s);
                    const PreviewFrame p = previewFrame(s, s.width, s.height, 4);
                    const double c0 = cpuNowMs();
                    const FrameStats f = renderer->render(p.scene, p.width, p.height, ro);
                    const double cpu = cpuNowMs() - c0;
                    r.compiled += f.programs - programs;
                    programs = f.programs;
                    r.ms.push_back(f.milliseconds);
                    r.cpuMs.push_back(cpu);
                    r.stages.push_back(f.stages);
                    worst = std::max(worst, f.milliseconds);
                    if (f.milliseconds >= worstAll) worstAll = f.milliseconds, r.worstCpuMs = cpu;
                    log("\r  %s: round %d step %zu/%zu %8.1f ms   ", e.name.c_str(), round + 1, k + 1, e.steps.size(),
                        f.milliseconds);
                    if (steps) stepRow(steps, d.name, e.name, round + 1, k + 1, f, cpu);
                }
                r.worsts.push_back(worst);
            }
            s = start;  // the next edit from the scene as loaded
            log("\n");
            // The worst step: the median over the rounds of each round's worst (one round: its
            // worst), so that one burst of the shared machine's load is not the result.
            const double worst = median(r.worsts);
            std::printf("%-26s %6zu %10.1f %10.1f %12.1f %10.1f %10.1f %10d\n", e.name.c_str(), e.steps.size(), median(r.ms),
                        worst, worstAll, median(r.cpuMs), r.worstCpuMs, r.compiled);
            if (o.stages) {
                printStages("median step", medianStages(r.stages));
                const auto w = std::max_element(r.ms.begin(), r.ms.end());
                printStages("worst step", r.stages[std::size_t(w - r.ms.begin())]);
            }
            if (csv)
                csv << d.name << ',' << e.name << ',' << e.steps.size() << ',' << fmt("%.3f", median(r.ms)) << ','
                    << fmt("%.3f", worst) << ',' << r.compiled << ',' << o.rounds << ',' << fmt("%.3f", worstAll) << ','
                    << fmt("%.3f", median(r.cpuMs)) << ',' << fmt("%.3f", r.worstCpuMs) << '\n';
        }
    }
    return 0;
}

} // namespace halo::bench
