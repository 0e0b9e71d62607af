// Callout anchors: which label each pixel of the view shows, and a point of each label's visible
// surface (Callouts.h states the method).
#include "halo/Callouts.h"

#include "halo/Error.h"
#include "halo/FramePlan.h"
#include "halo/LabelMap.h"
#include "halo/Picking.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

#include "Parallel.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>

namespace halo {

namespace {

// One frame's rays against the volume, its transfer function and the label styles; the same
// sample positions as the renderer (FrameSetup) and pickFirstHit.
class LabelRays {
public:
    LabelRays(const Volume& volume, const Scene& scene, const LabelMap& labels, int width, int height)
        : volume_(volume), labels_(labels), width_(width), height_(height) {
        // Without halos the plan needs no gradient scale (a pass over the volume).
        Scene s = scene;
        s.halos.clear();
        const FramePlan plan = makeFramePlan(s, volume, width, height, -1, {}, &labels);
        fs_ = plan.setup;
        const std::size_t n = labels.entries.size();
        show_.assign(n, 1.0);
        solid_.assign(n, 0.0);
        if (plan.usesLabels() && plan.labelCount == int(n))
            for (std::size_t i = 0; i < n; ++i) {
                show_[i] = plan.labelTable[kLabelRowShow * n + i].r;
                solid_[i] = plan.labelTable[kLabelRowShow * n + i].g;
            }
        for (int i = 0; i < kTable; ++i) alpha_[std::size_t(i)] = std::clamp(scene.transferFunction.evaluate(double(i) / (kTable - 1)).a, 0.0, 1.0);
        eyeToWorld_ = glm::inverse(fs_.view);
    }

    std::optional<LabelHit> cast(double x, double y) const {
        if (x < 0 || y < 0 || x >= width_ || y >= height_) return std::nullopt;
        glm::dvec3 o, d;
        fs_.rayAt(x, y, o, d);
        int k0 = 0, k1 = -1;
        if (!fs_.sliceRange(o, d, k0, k1)) return std::nullopt;
        const Ray r{o, d, glm::dvec3(fs_.eyeToTex * glm::dvec4(o, 1)), glm::dmat3(fs_.eyeToTex) * d, -d.z, -o.z, k0, k1};
        // Pass 1: each label's share of the pixel's opacity.
        std::vector<std::pair<int, double>> totals;
        march(r, [&](int, int label, double w) {
            auto it = std::find_if(totals.begin(), totals.end(), [&](const auto& p) { return p.first == label; });
            if (it == totals.end()) totals.emplace_back(label, w);
            else it->second += w;
            return true;
        });
        if (totals.empty()) return std::nullopt;
        auto best = totals.begin();
        for (auto it = totals.begin(); it != totals.end(); ++it)
            if (it->second > best->second || (it->second == best->second && it->first < best->first)) best = it;
        if (best->second < kCalloutMinShare) return std::nullopt;
        // Pass 2: where that label's share reaches half of its total.
        LabelHit hit;
        hit.label = best->first;
        hit.share = best->second;
        double acc = 0;
        int kHit = r.k1;
        march(r, [&](int k, int label, double w) {
            if (label != hit.label) return true;
            acc += w;
            if (acc < 0.5 * hit.share) return true;
            kHit = k;
            return false;
        });
        hit.world = glm::dvec3(eyeToWorld_ * glm::dvec4(r.o + sampleT(r, kHit) * r.d, 1.0));
        return hit;
    }

private:
    static constexpr int kTable = 4096;
    struct Ray {
        glm::dvec3 o, d, ot, dt;
        double c, d0;
        int k0, k1;
    };
    double sampleT(const Ray& r, int k) const { return (fs_.dmin + (k + 0.5) * fs_.step - r.d0) / r.c; }
    double alphaOf(double f) const {
        const double u = std::clamp(f, 0.0, 1.0) * (kTable - 1);
        const int i = std::min(int(u), kTable - 2);
        return alpha_[std::size_t(i)] + (u - i) * (alpha_[std::size_t(i) + 1] - alpha_[std::size_t(i)]);
    }
    // Front to back along the ray until it is opaque: fn(k, label, weight) for each label of
    // each sample, weight its part of the sample's contribution to the pixel's opacity; fn
    // returns false to stop.
    template <class F> void march(const Ray& r, F&& fn) const {
        const glm::ivec3 dv = volume_.dims(), dl = labels_.dims;
        const double expo = (fs_.step / r.c) / fs_.unitLength;
        double a = 0;
        for (int k = r.k0; k <= r.k1 && a < 0.99; ++k) {
            const glm::dvec3 t = r.ot + sampleT(r, k) * r.dt;
            const glm::dvec3 u = t * glm::dvec3(dv) - 0.5;
            const glm::dvec3 fl = glm::floor(u), w = u - fl;
            const glm::ivec3 i0(fl);
            std::array<double, 8> wt{};
            std::array<int, 8> lab{};
            double f = 0;
            for (int c = 0; c < 8; ++c) {
                const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
                wt[std::size_t(c)] = (dx ? w.x : 1 - w.x) * (dy ? w.y : 1 - w.y) * (dz ? w.z : 1 - w.z);
                const int x = std::clamp(i0.x + dx, 0, dv.x - 1), y = std::clamp(i0.y + dy, 0, dv.y - 1),
                          z = std::clamp(i0.z + dz, 0, dv.z - 1);
                f += wt[std::size_t(c)] * volume_.normalizedAt(x, y, z);
                lab[std::size_t(c)] = labels_.at(std::clamp(x, 0, dl.x - 1), std::clamp(y, 0, dl.y - 1), std::clamp(z, 0, dl.z - 1));
            }
            // The sample's opacity as the renderer's (CpuLabels.h, labelled): max(tf * show, solid)
            // of the blended rows; each voxel's label weighs in with its own opacity.
            const double tfa = alphaOf(f);
            double show = 0, solid = 0, sum = 0;
            std::array<double, 8> own{};
            for (std::size_t c = 0; c < 8; ++c) {
                const std::size_t l = std::size_t(lab[c]);
                show += wt[c] * show_[l];
                solid += wt[c] * solid_[l];
                own[c] = wt[c] * std::max(tfa * show_[l], solid_[l]);
                sum += own[c];
            }
            const double al = 1.0 - std::pow(1.0 - std::clamp(std::max(tfa * show, solid), 0.0, 1.0), expo);
            const double contrib = (1.0 - a) * al;
            a += contrib;
            if (contrib <= 0 || sum <= 0) continue;
            for (std::size_t c = 0; c < 8; ++c)
                if (own[c] > 0 && !fn(k, lab[c], contrib * own[c] / sum)) return;
        }
    }

    const Volume& volume_;
    const LabelMap& labels_;
    int width_, height_;
    FrameSetup fs_;
    glm::dmat4 eyeToWorld_{1.0};
    std::vector<double> show_, solid_;
    std::array<double, kTable> alpha_{};
};

// What the grid's pixels show: hits in row order, bottom row first.
struct LabelGrid {
    int w = 0, h = 0;
    double sx = 1, sy = 1;  // figure pixels a grid pixel
    std::vector<std::optional<LabelHit>> hits;
};

LabelGrid labelGrid(const Volume& volume, const Scene& scene, const LabelMap& labels, int width, int height) {
    LabelGrid g;
    const double s = double(kCalloutSearchSize) / std::max(width, height);
    g.w = std::max(1, int(std::lround(width * std::min(1.0, s))));
    g.h = std::max(1, int(std::lround(height * std::min(1.0, s))));
    g.sx = double(width) / g.w;
    g.sy = double(height) / g.h;
    g.hits.resize(std::size_t(g.w) * g.h);
    const LabelRays rays(volume, scene, labels, width, height);
    parallelFor(g.h, workerCount(), [&](int y) {
        for (int x = 0; x < g.w; ++x) g.hits[std::size_t(y) * g.w + x] = rays.cast((x + 0.5) * g.sx, (y + 0.5) * g.sy);
    });
    return g;
}

int showsLabel(const LabelGrid& g, int x, int y, int label) {
    const auto& h = g.hits[std::size_t(y) * g.w + x];
    return h && h->label == label;
}

// The hit of the grid pixel deepest inside the label's visible region (chamfer 3-4 distance to
// the nearest pixel that does not show it, the grid's border counting as such; ties: nearest the
// region's centroid, then the first in row order). Nothing when it shows on no pixel.
std::optional<LabelHit> deepestHit(const LabelGrid& g, int label, int* pixels = nullptr) {
    const int W = g.w, H = g.h;
    const int big = std::numeric_limits<int>::max() / 4;
    std::vector<int> dist(std::size_t(W) * H, 0);
    glm::dvec2 sum(0);
    int count = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            if (showsLabel(g, x, y, label)) {
                dist[std::size_t(y) * W + x] = big;
                sum += glm::dvec2(x, y);
                ++count;
            }
    if (pixels) *pixels = count;
    if (count == 0) return std::nullopt;
    auto at = [&](int x, int y) { return x < 0 || y < 0 || x >= W || y >= H ? 0 : dist[std::size_t(y) * W + x]; };
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            int& d = dist[std::size_t(y) * W + x];
            if (d) d = std::min({d, at(x - 1, y) + 3, at(x, y - 1) + 3, at(x - 1, y - 1) + 4, at(x + 1, y - 1) + 4});
        }
    for (int y = H - 1; y >= 0; --y)
        for (int x = W - 1; x >= 0; --x) {
            int& d = dist[std::size_t(y) * W + x];
            if (d) d = std::min({d, at(x + 1, y) + 3, at(x, y + 1) + 3, at(x + 1, y + 1) + 4, at(x - 1, y + 1) + 4});
        }
    const glm::dvec2 centroid = sum / double(count);
    int best = -1;
    double bestD2 = 0;
    for (int i = 0; i < W * H; ++i) {
        if (!dist[std::size_t(i)]) continue;
        const double d2 = glm::dot(glm::dvec2(i % W, i / W) - centroid, glm::dvec2(i % W, i / W) - centroid);
        if (best < 0 || dist[std::size_t(i)] > dist[std::size_t(best)] || (dist[std::size_t(i)] == dist[std::size_t(best)] && d2 < bestD2)) {
            best = i;
            bestD2 = d2;
        }
    }
    return g.hits[std::size_t(best)];
}

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

// "; the closest names: A, B, C" (the map's names nearest in edit distance, ignoring case).
std::string closestNames(const LabelMap& labels, const std::string& name) {
    std::vector<std::pair<std::size_t, std::string>> d;
    for (std::size_t i = 1; i < labels.entries.size(); ++i)
        d.emplace_back(editDistance(lower(name), lower(labels.entries[i].name)), labels.entries[i].name);
    std::sort(d.begin(), d.end());
    std::string s;
    for (std::size_t i = 0; i < std::min<std::size_t>(3, d.size()); ++i) s += (i ? ", " : "; the closest names: ") + d[i].second;
    return s;
}

} // namespace

std::optional<LabelHit> pickLabel(const Volume& volume, const Scene& scene, const LabelMap& labels, double x,
                                  double y, int width, int height) {
    return LabelRays(volume, scene, labels, width, height).cast(x, y);
}

int resolveCalloutLabel(const LabelMap& labels, const Callout& callout) {
    const int i = callout.value != 0 ? labels.indexOfValue(callout.value) : resolveLabel(labels, callout.name, 0);
    if (i > 0) return i;
    const std::string what = callout.value != 0 ? "label value " + std::to_string(callout.value) : "'" + callout.name + "'";
    throw InputError(labels.path + ": callout " + what + " is not a label of the map" + closestNames(labels, callout.name));
}

std::vector<Callout> calloutsFor(const std::string& list, const Volume& volume, const Scene& scene,
                                 const LabelMap& labels) {
    std::vector<Callout> out;
    auto add = [&](int i) {
        Callout c;
        c.name = labels.entries[std::size_t(i)].name;
        c.value = labels.entries[std::size_t(i)].value;
        if (std::none_of(out.begin(), out.end(), [&](const Callout& o) { return o.value == c.value; })) out.push_back(c);
    };
    if (list == "visible") {
        const LabelGrid g = labelGrid(volume, scene, labels, scene.width, scene.height);
        std::vector<int> count(labels.entries.size(), 0);
        for (const auto& h : g.hits)
            if (h && h->label > 0) ++count[std::size_t(h->label)];
        for (std::size_t i = 1; i < count.size(); ++i)
            if (count[i] >= kCalloutMinPixels) add(int(i));
        return out;
    }
    std::size_t pos = 0;
    while (pos <= list.size()) {
        const std::size_t comma = std::min(list.find(',', pos), list.size());
        std::string name = list.substr(pos, comma - pos);
        pos = comma + 1;
        name.erase(0, name.find_first_not_of(" \t"));
        name.erase(name.find_last_not_of(" \t") + 1);
        if (name.empty()) throw InputError("--callouts: an empty name in '" + list + "'");
        Callout c;
        c.name = name;
        const int i = resolveLabel(labels, name, 0);
        if (i > 0) add(i);
        else add(resolveCalloutLabel(labels, c));  // throws, naming it
    }
    return out;
}

void placeCalloutAnchors(Scene& scene, const Volume& volume, const LabelMap& labels, int width, int height,
                         std::vector<std::string>& notes) {
    std::optional<LabelGrid> grid;
    std::vector<std::string> hidden;
    for (Callout& c : scene.annotations.callouts) {
        if (c.anchored) continue;
        int i = 0;
        try {
            i = resolveCalloutLabel(labels, c);
        } catch (const InputError& e) {  // a scene's callout of another map: said, not fatal
            notes.push_back(std::string(e.what()) + "; left out");
            continue;
        }
        if (!grid) grid = labelGrid(volume, scene, labels, width, height);
        const auto hit = deepestHit(*grid, i);
        if (!hit) {
            hidden.push_back(c.name);
            continue;
        }
        c.name = labels.entries[std::size_t(i)].name;
        c.value = labels.entries[std::size_t(i)].value;
        c.anchor = hit->world;
        c.anchored = true;
    }
    if (!hidden.empty()) {
        std::string s = "callouts left out: ";
        for (std::size_t i = 0; i < hidden.size(); ++i) s += (i ? ", " : "") + hidden[i];
        notes.push_back(s + (hidden.size() > 1 ? " do" : " does") + " not show in this view");
    }
}

void layoutCallouts(AnnotationLayout& layout, const Scene& scene, const Volume& volume) {
    std::vector<CalloutTarget> targets;
    for (const Callout& c : scene.annotations.callouts) {
        if (!c.anchored) continue;
        const glm::dvec3 p = projectToView(scene, volume, c.anchor, layout.width, layout.height);
        const glm::dvec2 px(p.x, layout.height - p.y);
        if (p.z <= 0 || px.x < 0 || px.y < 0 || px.x > layout.width || px.y > layout.height) {
            layout.notes.push_back("callout " + c.name + " left out: its anchor lies outside the figure");
            continue;
        }
        targets.push_back({c.name, px});
    }
    layoutCalloutTargets(layout, targets);
}

void placeAndLayoutCallouts(Scene& scene, const Volume& volume, const LabelMap& labels, AnnotationLayout& layout,
                            std::vector<std::string>& notes) {
    placeCalloutAnchors(scene, volume, labels, layout.width, layout.height, notes);
    layoutCallouts(layout, scene, volume);
}

} // namespace halo
