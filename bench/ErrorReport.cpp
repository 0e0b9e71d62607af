#include "ErrorReport.h"

namespace halo::bench {

namespace {

const char* const kCsvHeader =
    "dataset,preset,size,M,sample_distance,N,half_resolution,reconstruction,surface_subsamples,median_ms,cpu_ms,fps,"
    "slices,generations,rmse,max_abs,ssim,stripe,nohalo_rmse,nohalo_stripe,pareto_rmse,pareto_stripe,scene_default,"
    "time_fraction_of_converged,ranked_by";

const GridPoint* sceneDefaultOf(const std::vector<GridPoint>& pts) {
    for (const auto& p : pts)
        if (p.sceneDefault) return &p;
    return nullptr;
}

nlohmann::json pointJson(const GridPoint& p) {
    return {{"M", p.m > 0 ? nlohmann::json(p.m) : nlohmann::json("depth")},
            {"sampleDistance", p.ds},
            {"N", p.n},
            {"halfResolution", p.half},
            {"reconstruction", reconstructionName(p.recon)},
            {"surfaceSubsamples", p.sub},
            {"medianMs", p.wallMs},
            {"cpuMs", p.cpuMs},
            {"timeFractionOfConverged", p.ms / p.convergedMs},
            {"slices", p.slices},
            {"generations", p.generations},
            {"rmse", p.err.rmse},
            {"stripe", p.err.stripe},
            {"nohaloRmse", p.floorRmse},
            {"nohaloStripe", p.floorStripe}};
}

// "M4 ds0.5 N4 s4: 312 ms (18% of converged), RMSE 0.0031 (1.1x floor), stripe 2.3/255 (1.2x floor)"
std::string describe(const GridPoint& p) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s: %.0f ms (%.1f%% of converged), RMSE %.4f (%.2fx its no-halo %.4f), stripe %.2f/255 "
                  "(%.2fx its no-halo %.2f)", pointLabel(p).c_str(), p.ms, 100 * p.ms / p.convergedMs, p.err.rmse,
                  p.err.rmse / std::max(p.floorRmse, 1e-9), p.floorRmse, p.err.stripe,
                  p.err.stripe / std::max(p.floorStripe, 1e-9), p.floorStripe);
    return buf;
}

// A setting apart from the template (whose N it keeps), to join templates of a scan.
std::string settingKey(const GridPoint& p) {
    std::ostringstream s;
    s << (p.m > 0 ? "M" + std::to_string(p.m) : std::string("Mdepth")) << " ds" << p.ds << (p.half ? " half" : "") << (p.recon == Reconstruction::CubicSlices ? " cubic" : "")
      << " s" << p.sub;
    return s.str();
}

} // namespace

void markPareto(std::vector<GridPoint>& pts, Metric k) {
    for (auto& p : pts) {
        bool front = true;
        for (const auto& q : pts)
            if (&q != &p && q.ms <= p.ms && q.value(k) <= p.value(k) && (q.ms < p.ms || q.value(k) < p.value(k))) {
                front = false;
                break;
            }
        (k == Metric::Rmse ? p.pareto : p.paretoStripe) = front;
    }
}

Floor floorOf(const std::vector<GridPoint>& pts) {
    const GridPoint* d = sceneDefaultOf(pts);
    if (!d) return {QualityBounds::kMinRmseFloor, 0};
    return {std::max(d->floorRmse, QualityBounds::kMinRmseFloor), d->floorStripe};
}

double boundOf(const Floor& f, double factor, Metric metric) {
    return metric == Metric::Rmse ? factor * f.rmse : factor * f.stripe + QualityBounds::kStripeSlack;
}

bool withinBound(const GridPoint& p, const Floor& f, double factor) {
    return p.err.rmse <= boundOf(f, factor, Metric::Rmse) && p.err.stripe <= boundOf(f, factor, Metric::Stripe);
}

const GridPoint* cheapestWithin(const std::vector<GridPoint>& pts, double factor) {
    const Floor f = floorOf(pts);
    const GridPoint* best = nullptr;
    for (const auto& p : pts)
        if (withinBound(p, f, factor) && (!best || p.ms < best->ms)) best = &p;
    return best;
}

ErrorReport::ErrorReport(const Options& o) : o_(o) {
    if (!o.csv.empty()) {
        csv_ = openCsv(o.csv);
        csv_ << kCsvHeader << '\n';
    }
}

void ErrorReport::add(const std::string& dataset, const std::string& preset, std::vector<GridPoint> pts) {
    if (pts.empty()) return;
    markPareto(pts, Metric::Rmse);
    markPareto(pts, Metric::Stripe);
    printTable(pts);
    writeRows(pts);
    for (Metric k : {Metric::Rmse, Metric::Stripe}) {
        std::vector<const GridPoint*> front;
        for (const auto& p : pts)
            if (p.onFront(k)) front.push_back(&p);
        std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->ms < b->ms; });
        std::printf("Pareto front (time, %s):", k == Metric::Rmse ? "RMSE" : "stripe");
        for (const GridPoint* p : front)
            std::printf("  [%s: %.0f ms, %.4g]", pointLabel(*p).c_str(), p->ms, p->value(k));
        std::printf("\n");
    }
    if (const GridPoint* d = sceneDefaultOf(pts))
        std::printf("scene default: %s%s%s\n", describe(*d).c_str(), d->pareto ? "; on the RMSE front" : "",
                    d->paretoStripe ? "; on the stripe front" : "");
    if (!o_.plot.empty()) plot(pts, dataset, preset);
    recommend(pts, dataset, preset);
    byDataset_[dataset].push_back(std::move(pts));
    ++runs_;
}

void ErrorReport::printTable(const std::vector<GridPoint>& pts) const {
    std::vector<const GridPoint*> sorted;
    for (const auto& p : pts) sorted.push_back(&p);
    std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->ms < b->ms; });
    std::printf("%-28s %9s %8s %8s %7s %8s %8s %8s %8s %s\n", "setting", o_.cost == "cpu" ? "CPU ms" : "median ms", "t/t_conv", "RMSE", "SSIM",
                "no-halo", "stripe", "no-halo", "gens", "front");
    for (const GridPoint* p : sorted)
        std::printf("%-28s %9.1f %8.3f %8.5f %7.4f %8.5f %8.2f %8.2f %8.1f %s%s%s\n", pointLabel(*p).c_str(), p->ms,
                    p->ms / p->convergedMs, p->err.rmse, p->err.ssim, p->floorRmse, p->err.stripe, p->floorStripe,
                    p->generations, p->pareto ? "R" : "", p->paretoStripe ? "S" : "", p->sceneDefault ? "  <- scene default" : "");
}

void ErrorReport::writeRows(const std::vector<GridPoint>& pts) {
    if (!csv_) return;
    for (const auto& p : pts)
        csv_ << p.dataset << ',' << p.preset << ',' << o_.size << ',' << (p.m > 0 ? std::to_string(p.m) : "depth") << ',' << p.ds << ',' << p.n << ',' << int(p.half) << ','
             << reconstructionName(p.recon) << ',' << p.sub << ',' << fmt("%.3f", p.wallMs) << ',' << fmt("%.3f", p.cpuMs)
             << ',' << fmt("%.4f", 1000.0 / p.wallMs)
             << ',' << fmt("%.1f", p.slices) << ',' << fmt("%.1f", p.generations) << ',' << fmt("%.6f", p.err.rmse) << ','
             << fmt("%.6f", p.err.maxAbs) << ',' << fmt("%.6f", p.err.ssim) << ',' << fmt("%.4f", p.err.stripe) << ','
             << fmt("%.6f", p.floorRmse) << ',' << fmt("%.4f", p.floorStripe) << ',' << int(p.pareto) << ','
             << int(p.paretoStripe) << ',' << int(p.sceneDefault) << ',' << fmt("%.4f", p.ms / p.convergedMs) << ','
             << o_.cost << '\n';
    csv_.flush();
}

void ErrorReport::plot(const std::vector<GridPoint>& pts, const std::string& dataset, const std::string& preset) const {
    fs::path pp(o_.plot);
    std::string stem = (pp.parent_path() / pp.stem()).string();
    if (o_.datasets.size() * o_.presets.size() > 1 || !o_.fromCsv.empty()) stem += "_" + dataset + "_" + preset;
    const GridPoint* deflt = sceneDefaultOf(pts);
    double refMs = 0;
    for (const auto& p : pts)
        if (p.recon == Reconstruction::Linear) refMs = std::max(refMs, p.convergedMs);
    for (Metric k : {Metric::Rmse, Metric::Stripe}) {
        std::vector<PlotLevel> levels;
        if (deflt) {
            const Floor fl = floorOf(pts);
            char buf[96];
            std::snprintf(buf, sizeof buf, k == Metric::Rmse ? "RMSE floor (%.4f)" : "no-halo floor at the scene default (%.2f)",
                          k == Metric::Rmse ? fl.rmse : fl.stripe);
            levels.push_back({k == Metric::Rmse ? fl.rmse : fl.stripe, buf});
            for (const auto& [factor, name] : {std::pair{QualityBounds::kFinal, "final"}, std::pair{QualityBounds::kDraft, "draft"}}) {
                std::snprintf(buf, sizeof buf, "%s bound (%.3g)", name, boundOf(fl, factor, k));
                levels.push_back({boundOf(fl, factor, k), buf});
            }
        }
        std::ostringstream title;
        title << dataset << ", " << preset << ", " << o_.size << "x" << o_.size << ": "
              << (k == Metric::Rmse ? "RMSE" : "stripe measure") << " vs frame time (" << o_.contextName
              << (o_.cost == "cpu" ? ", CPU time" : "") << ")";
        const std::string path = stem + (k == Metric::Rmse ? "" : "_stripe") + pp.extension().string();
        drawPlot(path, pts, k, title.str(), refMs, deflt, levels);
        std::printf("plot: %s\n", path.c_str());
    }
}

void ErrorReport::recommend(const std::vector<GridPoint>& pts, const std::string& dataset, const std::string& preset) {
    const GridPoint* fin = cheapestWithin(pts, QualityBounds::kFinal);
    const GridPoint* draft = cheapestWithin(pts, QualityBounds::kDraft);
    const Floor fl = floorOf(pts);
    nlohmann::json j{{"dataset", dataset}, {"preset", preset}, {"floor", {{"rmse", fl.rmse}, {"stripe", fl.stripe}}}};
    if (const GridPoint* d = sceneDefaultOf(pts)) j["sceneDefault"] = pointJson(*d);
    j["final"] = fin ? pointJson(*fin) : nlohmann::json();
    j["draft"] = draft ? pointJson(*draft) : nlohmann::json();
    json_.push_back(j);
    if (!o_.recommend) return;
    std::printf("floor %s %s: RMSE %.4f, stripe %.2f/255 (the scene default's no-halo pair; RMSE at least 1/255)\n",
                dataset.c_str(), preset.c_str(), fl.rmse, fl.stripe);
    for (const auto& [factor, name, p] : {std::tuple{QualityBounds::kFinal, "final", fin}, std::tuple{QualityBounds::kDraft, "draft", draft}})
        std::printf("recommend %s %s %s (RMSE <= %.4f, stripe <= %.2f): %s\n", dataset.c_str(), preset.c_str(), name,
                    boundOf(fl, factor, Metric::Rmse), boundOf(fl, factor, Metric::Stripe),
                    p ? describe(*p).c_str() : "none of the grid");
}

// The setting (apart from N, the template's) that meets the bound for every template of the
// scan at the least total time: what one studio choice for all templates can be.
void ErrorReport::recommendJoint(const std::string& dataset) {
    const auto& runs = byDataset_[dataset];
    if (runs.size() < 2) return;
    for (const bool isFinal : {true, false}) {
        const double factor = isFinal ? QualityBounds::kFinal : QualityBounds::kDraft;
        std::map<std::string, std::pair<std::size_t, double>> ok;  // key -> templates met, total ms
        for (const auto& pts : runs) {
            const Floor fl = floorOf(pts);
            for (const auto& p : pts)
                if (withinBound(p, fl, factor)) {
                    auto& e = ok[settingKey(p)];
                    e.first += 1, e.second += p.ms;
                }
        }
        std::string best;
        double bestMs = 1e300;
        for (const auto& [key, e] : ok)
            if (e.first == runs.size() && e.second < bestMs) best = key, bestMs = e.second;
        if (o_.recommend)
            std::printf("recommend %s all %zu templates %s: %s\n", dataset.c_str(), runs.size(), isFinal ? "final" : "draft",
                        best.empty() ? "none of the grid" : (best + " (" + fmt("%.0f", bestMs) + " ms together)").c_str());
        json_.push_back({{"dataset", dataset}, {"preset", "*"}, {isFinal ? "final" : "draft", best}});
    }
}

void ErrorReport::finish() {
    for (const auto& [dataset, runs] : byDataset_) recommendJoint(dataset);
    if (o_.recommendJson.empty()) return;
    nlohmann::json doc{{"format", "halo-bench-recommendation"},
                       {"version", 1},
                       {"size", o_.size},
                       {"context", o_.contextName},
                       {"factors", {{"final", QualityBounds::kFinal}, {"draft", QualityBounds::kDraft},
                                    {"stripeSlack", QualityBounds::kStripeSlack},
                                    {"minRmseFloor", QualityBounds::kMinRmseFloor}}},
                       {"results", json_}};
    writeFileAtomic(o_.recommendJson, doc.dump(2) + "\n");
    std::printf("recommendation: %s\n", o_.recommendJson.c_str());
}

} // namespace halo::bench

namespace halo::bench {

/// error mode with --from-csv: the tables, fronts, plots and recommendation again from a CSV this
/// mode wrote, without rendering.
int replot(const Options& o) {
    std::ifstream f(o.fromCsv);
    if (!f) throw InputError(o.fromCsv + ": cannot read");
    std::string line;
    std::getline(f, line);
    if (line != kCsvHeader)
        throw InputError(o.fromCsv + ": not a CSV of this version of halo-bench error (header '" + line + "')");
    std::vector<std::pair<std::string, std::vector<GridPoint>>> groups;
    int row = 1, size = 0;
    std::string cost;
    while (std::getline(f, line)) {
        ++row;
        std::vector<std::string> c;
        std::stringstream ss(line);
        std::string item;
        while (std::getline(ss, item, ',')) c.push_back(item);
        GridPoint p;
        try {
            if (c.size() != 25 || !parseReconstruction(c[7], p.recon)) throw std::invalid_argument("fields");
            p.dataset = c[0], p.preset = c[1], size = std::stoi(c[2]);
            p.m = c[3] == "depth" ? 0 : std::stoi(c[3]), p.ds = std::stod(c[4]), p.n = std::stoi(c[5]), p.half = c[6] == "1";
            p.sub = std::stoi(c[8]), p.wallMs = std::stod(c[9]), p.cpuMs = std::stod(c[10]);
            p.slices = std::stod(c[12]), p.generations = std::stod(c[13]);
            p.err.rmse = std::stod(c[14]), p.err.maxAbs = std::stod(c[15]), p.err.ssim = std::stod(c[16]);
            p.err.stripe = std::stod(c[17]), p.floorRmse = std::stod(c[18]), p.floorStripe = std::stod(c[19]);
            p.sceneDefault = c[22] == "1";
            cost = c[24];
            if (cost != "cpu" && cost != "wall") throw std::invalid_argument("ranked_by");
            p.ms = cost == "cpu" ? p.cpuMs : p.wallMs;
            p.convergedMs = p.ms / std::stod(c[23]);
        } catch (const std::exception&) {
            throw InputError(o.fromCsv + ": row " + std::to_string(row) + " is malformed: '" + line + "'");
        }
        const std::string key = p.dataset + "\n" + p.preset;
        if (groups.empty() || groups.back().first != key) groups.push_back({key, {}});
        groups.back().second.push_back(p);
    }
    if (groups.empty()) throw InputError(o.fromCsv + ": no rows");
    Options withSize = o;  // the plots' titles say the size the CSV was measured at
    withSize.size = size;
    withSize.cost = cost;
    ErrorReport report(withSize);
    for (auto& [key, pts] : groups) {
        const std::string dataset = pts.front().dataset, preset = pts.front().preset;
        std::printf("\n%s, %s (from %s)\n", dataset.c_str(), preset.c_str(), o.fromCsv.c_str());
        report.add(dataset, preset, std::move(pts));
    }
    report.finish();
    return 0;
}

} // namespace halo::bench
