// halo-bench edit: edits replayed through the studio's preview path (previewFrame at 1/4 of the
// view, what HaloView renders while the user drags), one preview frame a step, timed with
// FrameStats::milliseconds, with the programs compiled after the scene's first frames counted
// (FrameStats::programs). See bench/README.md, "Edit latency".
#include "Bench.h"

#include "halo/WarmPrograms.h"

#include <functional>

namespace halo::bench {

namespace {

struct EditStep {
    double ms = 0;
    int compiled = 0;
};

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

} // namespace

int Bench::edit() {
    std::ofstream csv;
    if (!o.csv.empty()) {
        csv = openCsv(o.csv);
        csv << "dataset,edit,steps,median_ms,worst_ms,programs_compiled\n";
    }
    const std::string preset = o.presetGiven ? o.presets.front() : "dark-depth-halo";
    int programs = 0;  // compiled so far (FrameStats::programs counts from the renderer's start)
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
        std::printf("view %dx%d, preview %dx%d (1/4, ds %g), template %s, programs warmed before the first frame: %s\n",
                    s.width, s.height, first.width, first.height, first.scene.render.sampleDistance, preset.c_str(),
                    o.warm ? "yes" : "no");
        // The scene loads: the reachable programs (WarmPrograms.h) at both sizes, then its first
        // preview and its first full frame, as the studio shows them.
        const auto w0 = std::chrono::steady_clock::now();
        if (o.warm) {
            warmPrograms(*renderer, first.scene, first.width, first.height);
            programs = warmPrograms(*renderer, s, s.width, s.height);
        }
        const double warmMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
        const FrameStats p0 = renderer->render(first.scene, first.width, first.height);
        const FrameStats f0 = renderer->render(s, s.width, s.height);
        std::printf("scene load: warming %.0f ms, first preview %.1f ms, first full frame %.1f ms; %d programs so far, "
                    "%d of them compiled by the first frames\n",
                    warmMs, p0.milliseconds, f0.milliseconds, f0.programs, f0.programs - programs);
        std::printf("\n%-26s %6s %10s %10s %18s\n", "edit", "steps", "median ms", "worst ms", "programs compiled");
        programs = f0.programs;
        for (const Edit& e : edits(preset)) {
            std::vector<double> ms;
            int compiled = 0;
            for (const auto& step : e.steps) {
                step(s);
                const PreviewFrame p = previewFrame(s, s.width, s.height, 4);
                const FrameStats st = renderer->render(p.scene, p.width, p.height);
                ms.push_back(st.milliseconds);
                compiled += st.programs - programs;
                programs = st.programs;
                log("\r  %s: step %zu/%zu %8.1f ms   ", e.name.c_str(), ms.size(), e.steps.size(), st.milliseconds);
            }
            log("\n");
            const auto w = std::max_element(ms.begin(), ms.end());
            const double worst = *w;
            std::printf("%-26s %6zu %10.1f %10.1f %18d   worst at step %d\n", e.name.c_str(), ms.size(), median(ms), worst,
                        compiled, int(w - ms.begin()) + 1);
            if (csv)
                csv << d.name << ',' << e.name << ',' << ms.size() << ',' << fmt("%.3f", median(ms)) << ','
                    << fmt("%.3f", worst) << ',' << compiled << '\n';
        }
    }
    return 0;
}

} // namespace halo::bench
