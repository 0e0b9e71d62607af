// CPU reference renderer in double precision: the stages of the GL renderer
// (render/gl/src/pipeline/, docs/halo-pipeline.md) by the same names, computed independently. It
// shares with the GL path only the definition of where samples lie (FrameSetup), the frame's
// plan (FramePlan: which channels are active, M, the depth window) and the constants
// (PipelineConstants.h). Every decision we made where the paper is silent is written, with the
// test that holds it, in docs/halo-pipeline.md ("Decisions"); the shaders cite the same page.
#include "halo/CpuReference.h"

#include "halo/Error.h"
#include "halo/FramePlan.h"
#include "halo/LabelMap.h"
#include "CpuLabels.h"
#include "CpuProfile.h"
#include "CpuSampler.h"
#include "halo/PipelineConstants.h"
#include "halo/Scene.h"
#include "halo/Smoothing.h"
#include "halo/Volume.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace halo {

using cpu::LabelSample;
using cpu::LabelSampler;
using cpu::labelled;
using cpu::mapProfile;
using cpu::mapProfileFiltered;
using cpu::Sampler;

namespace {

// h_p: 1 inside the focus sphere, a smoothstep over the transition, a hard edge without one.
double focusWeight(const FocusRegion& f, const glm::dvec3& pWorld) {
    if (!f.enabled) return 1.0;
    const double r = glm::length(pWorld - f.point);
    if (!(f.transition > 0)) return r <= f.radius ? 1.0 : 0.0;
    const double t = std::clamp((r - f.radius) / f.transition, 0.0, 1.0);
    return 1.0 - t * t * (3.0 - 2.0 * t);
}

// A colour volume's colours, one sampler a component in [0, 1] (GL: an RGB8 texture, trilinear).
std::array<Sampler, 3> colorSamplers(const Volume& v) {
    std::array<Sampler, 3> s;
    std::vector<float> c(v.voxelCount());
    for (int k = 0; k < 3; ++k) {
        for (std::size_t i = 0; i < c.size(); ++i) c[i] = float(v.colors()[3 * i + std::size_t(k)]) / 255.0f;
        s[std::size_t(k)] = Sampler(v.dims(), c);
    }
    return s;
}

} // namespace

namespace {

// One frame on the CPU, stage by stage.
class CpuFrame {
public:
    CpuFrame(const Volume& volume, const Scene& scene, int width, int height, const CpuRenderOptions& options)
        : scene_(scene), rs_(scene.render), plan_(makeFramePlan(scene, volume, width, height, -1, options.window, options.labels)), fs_(plan_.setup),
          sample_(Sampler(volume).cubicAlong(plan_.cubicAxis).smooth(plan_.smooth)),
          gradSample_(plan_.smoothedGradients() ? Sampler(volume, plan_.gradientSigma).cubicAlong(plan_.cubicAxis).smooth(plan_.smooth) : Sampler()),
          colors_(plan_.volumeColors ? colorSamplers(volume) : std::array<Sampler, 3>{}), labels_(options.labels, plan_),
          solid_(plan_.labelSolid && options.labels ? Sampler(volume.dims(), solidLabelField(*options.labels, plan_)) : Sampler()), w_(width), h_(height), np_(std::size_t(width) * height),
          threads_(workerCount(options.threads)), colorTermination_(options.colorTermination ? plan_.colorTermination : 2.0),
          spacing_(volume.spacing()), texStep_(1.0 / glm::dvec3(fs_.dims)), eyeToWorld_(glm::inverse(fs_.view)),
          worldToEye3_(glm::dmat3(fs_.view)), nc_(plan_.groups * kHaloGroupSize), color_(np_, glm::dvec4(0)),
          seed_(np_ * nc_, 0.0), acc_(np_ * nc_, 0.0), field_(np_ * nc_, 0.0) {
        setupRays();
        for (int j = 0; j < kMaxHalos; ++j)
            if (filtered(j))
                profileIntegral_[std::size_t(j)] = plan_.halos[j].params.profile.premultipliedIntegral(kProfileSize);
    }

    Image run(const CpuRenderOptions& options, CpuFrameBuffers* buffers);

private:
    struct Ray { glm::dvec3 oTex, dTex, oWorld, dWorld, oEye, dEye; double c, d0; int k0, k1; };

    void setupRays();
    // Slab pass: chunk [kBegin, kEnd] of every ray; the seeds go straight into S (the merge).
    void slabPass(int kBegin, int kEnd);
    void rayChunk(std::size_t pi, int kBegin, int kEnd);
    // The colour and opacity at p of value f: the transfer function's (the volume's own colours
    // where the plan uses them), labels applied.
    glm::dvec4 classified(const glm::dvec3& p, double f, const LabelSample& ls) const {
        glm::dvec4 tf = scene_.transferFunction.evaluate(f);
        if (plan_.volumeColors) tf = glm::dvec4(colors_[0](p), colors_[1](p), colors_[2](p), tf.a);
        return labelled(tf, ls);
    }
    // A sample's colour c (classified, labels applied) shaded with the normal of the world
    // gradient g (a solid label's own within it), tinted by the occlusive halos occ.
    glm::dvec3 shadedColor(const Ray& r, const glm::dvec3& p, const glm::dvec4& c, const glm::dvec3& g,
                           const LabelSample& ls, const std::array<glm::dvec4, kMaxHalos>& occ) const;
    // Slice sample k at ray parameter t (point p, classified c, world gradient g) shaded and
    // composited onto I, with its segment's surface sub-samples where it weighs enough.
    void compositeSample(const Ray& r, int k, double t, const glm::dvec3& p, const glm::dvec4& c, const glm::dvec3& g,
                         const LabelSample& ls, const std::array<glm::dvec4, kMaxHalos>& occ, double expo,
                         glm::dvec4& I) const;
    glm::dvec3 gradientAt(const glm::dvec3& p) const;
    double cutWeight(const glm::dvec3& pTex, const glm::dvec3& pEye) const;
    // h_v and h_p of every channel at a point, and whether it can seed at all.
    struct SeedGate {
        HaloValues hv{}, hp{};
        double weight = 1;  // the cut weight
        bool live = false;
    };
    SeedGate seedGate(double f, double tfAlpha, const glm::dvec3& pWorld, double weight) const;
    // ls null: a seed crossing, where the channels seeded by their labels' edges take no part.
    void seedAt(const Ray& r, const SeedGate& gate, const glm::dvec3& g, const LabelSample* ls, double* S) const;
    // A slice sample's seed inputs, kept for the crossing between it and the next slice's.
    struct SeedPoint {
        SeedGate gate;
        glm::dvec3 g{0};  // world gradient
    };
    SeedPoint seedPoint(const Ray& r, double t, LabelSample* ls = nullptr) const;
    void seedCrossing(const Ray& r, const SeedPoint& a, const SeedPoint& b, double* S) const;
    // Generation: the field of S for every active channel, queued for the depth window.
    void generation();
    // The seeds averaged over each field pixel of a reduced field (into reducedSeed_).
    void reduceSeeds();
    // Update: running max of the masked field; the emissive channels' increases composited
    // together, as media mixed over the chunk (docs/halo-pipeline.md, "Update").
    /// Applies a field generated after chunk `chunk` (its depth fade: FramePlan::depthFadeStrengths).
    void update(const std::vector<double>& field, int chunk);
    Image finalPass() const;
    // A halo channel's profile at intensity t, filtered over the footprint w where the plan says.
    bool filtered(int j) const { return ((plan_.filterMask >> j) & 1) != 0; }
    glm::dvec4 profile(int j, double t, double w) const {
        return filtered(j) ? mapProfileFiltered(profileIntegral_[std::size_t(j)], plan_.halos[j], t, w) : mapProfile(plan_.halos[j], t);
    }
    // The intensity image `img` (nc_ channels a pixel) spans within pixel (x, y), channel j: half
    // the central differences' length, clamped at the frame's edges (fieldFootprint in common.glsl).
    double footprint(const std::vector<double>& img, int x, int y, int j) const {
        auto at = [&](int u, int v) {
            return img[(std::size_t(std::clamp(v, 0, h_ - 1)) * w_ + std::clamp(u, 0, w_ - 1)) * nc_ + j];
        };
        const double dx = at(x + 1, y) - at(x - 1, y), dy = at(x, y + 1) - at(x, y - 1);
        return 0.5 * std::sqrt(dx * dx + dy * dy);
    }
    // The update's mask at frame pixel (x, y), channel j, of a field at the frame's resolution:
    // the seeds filtered by (1 4 1)/6 in x and y, edge pixels repeated (halo_gradient.frag's second output).
    double seedMask(int x, int y, int j) const {
        auto tap = [](int d) { return d == 0 ? kSeedMaskTapCentre : kSeedMaskTapOuter; };
        double m = 0.0;
        for (int dy = -1; dy <= 1; ++dy) {
            double row = 0.0;
            for (int dx = -1; dx <= 1; ++dx)
                row += tap(dx) * seed_[(std::size_t(std::clamp(y + dy, 0, h_ - 1)) * w_ + std::clamp(x + dx, 0, w_ - 1)) * nc_ + j];
            m += tap(dy) * row;
        }
        return m;
    }
    // A reduced field's value at frame pixel (x, y), channel j of `stride` a pixel: bilinear at
    // the pixel's centre in field pixels, clamped at the edges (GL: texture() with GL_LINEAR and
    // CLAMP_TO_EDGE).
    double bilinearField(const std::vector<double>& f, int x, int y, int stride = 1, int j = 0) const {
        const HaloFieldLayout& L = plan_.field;
        const double fscale = L.scale();
        auto at = [&](int u, int v) {
            return f[(std::size_t(std::clamp(v, 0, L.height - 1)) * L.width + std::clamp(u, 0, L.width - 1)) * stride + j];
        };
        const double u = (x + 0.5) / fscale - 0.5, v = (y + 0.5) / fscale - 0.5;
        const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
        const double a = u - x0, b = v - y0;
        return (1 - a) * (1 - b) * at(x0, y0) + a * (1 - b) * at(x0 + 1, y0) + (1 - a) * b * at(x0, y0 + 1) +
               a * b * at(x0 + 1, y0 + 1);
    }

    const Scene& scene_;
    const RenderSettings& rs_;
    const FramePlan plan_;
    const FrameSetup& fs_;
    const Sampler sample_;
    const Sampler gradSample_;  // the smoothed values the gradients come from, when the plan smooths
    const std::array<Sampler, 3> colors_;  // the volume's own colours, when the plan uses them
    const LabelSampler labels_;
    const Sampler solid_;  // the solid labels' blurred field (solidLabelField), when the plan has one
    const int w_, h_;
    const std::size_t np_;
    const int threads_;
    const double colorTermination_;  // FramePlan::colorTermination, 2 where the options turn it off
    const glm::dvec3 spacing_, texStep_;
    const glm::dmat4 eyeToWorld_;
    const glm::dmat3 worldToEye3_;
    const int nc_;  // halo channels a pixel: the plan's groups of four
    std::vector<Ray> rays_;
    std::vector<glm::dvec4> color_;
    std::vector<double> seed_, acc_, field_;  // nc_ a pixel
    std::deque<std::pair<std::vector<double>, int>> pending_;  // fields waiting out the depth window, and their chunk
    void updateOldest() {  // the oldest waiting field, mixed with the next by lagBlend (haloLag); the last alone
        const auto& [f, chunk] = pending_.front();
        update(pending_.size() < 2 ? f : mixFields(f, pending_[1].first, plan_.lagBlend), chunk);
    }
    std::vector<double> reducedSeed_;
    std::array<std::vector<glm::dvec4>, kMaxHalos> profileIntegral_;  // the profile filter's tables
    int generations_ = 0;
};

void CpuFrame::setupRays() {
    rays_.resize(np_);
    for (int y = 0; y < h_; ++y)
        for (int x = 0; x < w_; ++x) {
            glm::dvec3 o, d;
            fs_.ray(x, y, o, d);
            Ray& r = rays_[std::size_t(y) * w_ + x];
            r.oTex = glm::dvec3(fs_.eyeToTex * glm::dvec4(o, 1));
            r.dTex = glm::dmat3(fs_.eyeToTex) * d;
            r.oWorld = glm::dvec3(eyeToWorld_ * glm::dvec4(o, 1));
            r.dWorld = glm::dmat3(eyeToWorld_) * d;
            r.oEye = o;
            r.dEye = d;
            r.c = -d.z;
            r.d0 = -o.z;
            if (!fs_.sliceRange(o, d, r.k0, r.k1)) { r.k0 = 1; r.k1 = 0; }
        }
}

glm::dvec3 CpuFrame::gradientAt(const glm::dvec3& p) const {
    const Sampler& f = gradSample_.empty() ? sample_ : gradSample_;
    glm::dvec3 g;
    for (int ax = 0; ax < 3; ++ax) {
        glm::dvec3 e(0);
        e[ax] = texStep_[ax];
        g[ax] = (f(p + e) - f(p - e)) / (2.0 * spacing_[ax]) * fs_.unitLength;
    }
    return fs_.axes * g;  // index axes -> world
}

// Seeds fade in with the distance from the nearest cut surface: the crop box (the volume's box
// unless cropped) and the clip planes (docs/halo-pipeline.md).
double CpuFrame::cutWeight(const glm::dvec3& pTex, const glm::dvec3& pEye) const {
    if (!(plan_.cutFade > 0)) return 1.0;
    double d = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
        d = std::min({d, (pTex[a] - fs_.clipLo[a]) * fs_.extent[a], (fs_.clipHi[a] - pTex[a]) * fs_.extent[a]});
    for (const glm::dvec4& pl : fs_.planesEye) d = std::min(d, pl.w - glm::dot(glm::dvec3(pl), pEye));
    const double t = std::clamp(d / plan_.cutFade, 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// h_v and h_p at a point (value, opacity, position). A point where no active channel has both
// above 0, or on a cut, seeds 0 whatever its gradient, which is then not computed.
CpuFrame::SeedGate CpuFrame::seedGate(double f, double tfAlpha, const glm::dvec3& pWorld, double weight) const {
    SeedGate s;
    s.weight = weight;
    for (int j = 0; j < nc_; ++j) {
        const HaloChannel& h = plan_.halos[j];
        if (!h.active) continue;
        s.hv[j] = h.linked ? (plan_.tfMaxAlpha > 0 ? tfAlpha / plan_.tfMaxAlpha : 0.0) : h.params.valueInfluence.evaluate(f);
        s.hp[j] = focusWeight(h.params.focus, pWorld);
        s.live = s.live || (s.hv[j] > 0 && s.hp[j] > 0);
    }
    s.live = s.live && weight > 0;
    return s;
}

// The seeds of every halo at one point (its gate, world gradient), max-ed into S (Section
// 3.1; the edge term capped, docs/halo-pipeline.md).
// A channel limited to labels is seeded by the edges of its h_l instead of the data's: edge term
// min(1, |grad h_l|) times the contour term of h_l's normal (docs/halo-pipeline.md, "Label
// influence"; slab_label_seeds.glsl, labelSeedAt).
void CpuFrame::seedAt(const Ray& r, const SeedGate& gate, const glm::dvec3& gData, const LabelSample* ls,
                      double* S) const {
    if (!gate.live) return;
    for (int j = 0; j < nc_; ++j) {
        const HaloChannel& h = plan_.halos[j];
        if (!h.active) continue;
        const bool byLabel = (plan_.labelMask >> j) & 1;
        if (byLabel && !ls) continue;
        glm::dvec3 g = gData;
        if (byLabel) {
            glm::dvec3 gi;
            for (int a = 0; a < 3; ++a) gi[a] = ls->grad[std::size_t(a)][j] / spacing_[a] * fs_.unitLength;
            g = fs_.axes * gi;
        }
        const double gm = glm::length(g);
        const bool hasNormal = gm > kGradientEpsilon;
        if (byLabel && !hasNormal) continue;
        const glm::dvec3 n = hasNormal ? -g / gm : glm::dvec3(0);
        const double ndv = hasNormal ? std::fabs(glm::dot(n, r.dWorld)) : 1.0;
        const glm::dvec3 ne = worldToEye3_ * n;
        const double pl2 = ne.x * ne.x + ne.y * ne.y;
        const double hd = hasNormal && pl2 > kDirectionEpsilon ? h.params.directionalInfluence.evaluate(std::atan2(ne.x, ne.y))
                                                               : h.hdMean;
        const double edge = byLabel ? std::min(1.0, gm) * guardedPow(1.0 - ndv, h.beta)
                                    : std::min(kSeedEdgeCap, guardedPow(gm * h.gradientScale, h.alpha) * guardedPow(1.0 - ndv, h.beta));
        S[j] = std::max(S[j], std::clamp(gate.hv[j] * hd * gate.hp[j] * edge, 0.0, 1.0) * gate.weight);
    }
}

// The seed inputs at ray parameter t (as rayChunk computes a sample's), its labels into *ls.
CpuFrame::SeedPoint CpuFrame::seedPoint(const Ray& r, double t, LabelSample* ls) const {
    const glm::dvec3 p = r.oTex + t * r.dTex;
    const double f = sample_(p);
    const LabelSample l = labels_(p);
    SeedPoint sp;
    if (ls) *ls = l;
    sp.gate = seedGate(f, labelled(scene_.transferFunction.evaluate(f), l).a, r.oWorld + t * r.dWorld,
                       cutWeight(p, r.oEye + t * r.dEye));
    sp.g = gradientAt(p);
    return sp;
}

// Seed crossings (docs/halo-pipeline.md; slab_crossings.glsl, seedCrossing): where the gradient's
// component along the ray changes sign between two consecutive slice samples, the seed at the
// crossing from the two samples' inputs interpolated linearly to it.
void CpuFrame::seedCrossing(const Ray& r, const SeedPoint& a, const SeedPoint& b, double* S) const {
    const double da = glm::dot(a.g, r.dWorld), db = glm::dot(b.g, r.dWorld);
    if (!(da * db < 0)) return;
    const double u = da / (da - db);
    SeedGate gate;
    gate.weight = a.gate.weight + u * (b.gate.weight - a.gate.weight);
    for (int j = 0; j < nc_; ++j) {
        if (!plan_.halos[j].active) continue;
        gate.hv[j] = a.gate.hv[j] + u * (b.gate.hv[j] - a.gate.hv[j]);
        gate.hp[j] = a.gate.hp[j] + u * (b.gate.hp[j] - a.gate.hp[j]);
        gate.live = gate.live || (gate.hv[j] > 0 && gate.hp[j] > 0);
    }
    gate.live = gate.live && gate.weight > 0;
    seedAt(r, gate, a.g + u * (b.g - a.g), nullptr, S);
}

glm::dvec3 CpuFrame::shadedColor(const Ray& r, const glm::dvec3& p, const glm::dvec4& c, const glm::dvec3& g,
                                 const LabelSample& ls, const std::array<glm::dvec4, kMaxHalos>& occ) const {
    const double gm = glm::length(g);
    bool hasNormal = gm > kGradientEpsilon;
    glm::dvec3 n = hasNormal ? -g / gm : glm::dvec3(0);
    if (!solid_.empty() && ls.solid > 0) {  // within a solid label, its blurred field's normal
        glm::dvec3 gi;
        for (int ax = 0; ax < 3; ++ax) {
            glm::dvec3 e(0);
            e[ax] = texStep_[ax];
            gi[ax] = (solid_(p + e) - solid_(p - e)) / (2.0 * spacing_[ax]) * fs_.unitLength;
        }
        const glm::dvec3 gs = fs_.axes * gi;
        if (glm::length(gs) > kGradientEpsilon) {
            n = -glm::normalize(gs);
            hasNormal = true;
        }
    }
    glm::dvec3 rgb(c);
    if (rs_.shading && hasNormal) {
        const double ndl = std::fabs(glm::dot(n, -r.dWorld));
        const Lighting& L = rs_.lighting;
        rgb = glm::clamp(rgb * (L.ambient + L.diffuse * ndl) + glm::dvec3(L.specular * guardedPow(ndl, L.shininess)),
                         0.0, 1.0);
    }
    for (int j = 0; j < nc_; ++j)
        if (plan_.halos[j].active && !plan_.halos[j].emissive) rgb = glm::mix(rgb, glm::dvec3(occ[j]), occ[j].a);
    return rgb;
}

void CpuFrame::compositeSample(const Ray& r, int k, double t, const glm::dvec3& p, const glm::dvec4& c,
                               const glm::dvec3& g, const LabelSample& ls, const std::array<glm::dvec4, kMaxHalos>& occ,
                               double expo, glm::dvec4& I) const {
    double a = 1.0 - std::pow(1.0 - std::clamp(c.a, 0.0, 1.0), expo);
    const glm::dvec3 rgb = shadedColor(r, p, c, g, ls, occ);
    if (plan_.surfaceSubsamples > 1 && (1.0 - I.a) * a >= kSurfaceSubsampleWeight && k > r.k0) {
        // The segment from the previous slice's sample as sub-samples, this one the last
        // (slab_surface.glsl; RenderSettings::surfaceSubsamples).
        const int n = plan_.surfaceSubsamples;
        const double e = expo / n;
        for (int i = 1; i < n; ++i) {
            const double ti = t - (1.0 - double(i) / n) * fs_.step / r.c;
            const glm::dvec3 pi = r.oTex + ti * r.dTex;
            const LabelSample lsi = labels_(pi);
            const glm::dvec4 ci = classified(pi, sample_(pi), lsi);
            const double wi = (1.0 - I.a) * (1.0 - std::pow(1.0 - std::clamp(ci.a, 0.0, 1.0), e));
            I += glm::dvec4(shadedColor(r, pi, ci, gradientAt(pi), lsi, occ) * wi, wi);
        }
        a = 1.0 - std::pow(1.0 - std::clamp(c.a, 0.0, 1.0), e);
    }
    const double w = (1.0 - I.a) * a;
    I += glm::dvec4(rgb * w, w);
}

void CpuFrame::rayChunk(std::size_t pi, int kBegin, int kEnd) {
    const Ray& r = rays_[pi];
    const int ka = std::max(r.k0, kBegin), kb = std::min(r.k1, kEnd);
    glm::dvec4 I = color_[pi];
    double* S = &seed_[pi * nc_];
    if (ka > kb || I.a >= plan_.termination) return;
    // Occlusive halo colours from the accumulated field (constant over the chunk).
    std::array<glm::dvec4, kMaxHalos> occ{};
    for (int j = 0; j < nc_; ++j)
        if (plan_.halos[j].active && !plan_.halos[j].emissive)
            occ[j] = profile(j, acc_[pi * nc_ + j], footprint(acc_, int(pi % std::size_t(w_)), int(pi / std::size_t(w_)), j));
    const double expo = (fs_.step / r.c) / fs_.unitLength;
    const int substeps = plan_.seedSubsteps;
    const bool crossings = plan_.seedCrossings && plan_.anyHalo();
    SeedPoint prev;
    bool hasPrev = crossings && ka > r.k0;
    if (hasPrev) prev = seedPoint(r, (fs_.dmin + (ka - 0.5) * fs_.step - r.d0) / r.c);  // the last chunk's, again
    for (int k = ka; k <= kb; ++k) {
        const double t = (fs_.dmin + (k + 0.5) * fs_.step - r.d0) / r.c;
        const glm::dvec3 p = r.oTex + t * r.dTex;
        const double f = sample_(p);
        const LabelSample ls = labels_(p);
        const glm::dvec4 c = classified(p, f, ls);
        const glm::dvec3 g = gradientAt(p);
        // Colour stops at the colour termination opacity, the seeds go on (FramePlan::
        // colorTermination): from there a sample, its segment's sub-samples included, is
        // neither shaded nor composited. Tested once a slice sample, as the rays' own
        // termination is, after the whole segment before it.
        if (I.a < colorTermination_) compositeSample(r, k, t, p, c, g, ls, occ, expo, I);
        if (plan_.anyHalo()) {
            const SeedPoint cur{seedGate(f, c.a, r.oWorld + t * r.dWorld, cutWeight(p, r.oEye + t * r.dEye)), g};
            // With crossings, seed sub-steps on the segment from the previous point to this
            // sample, in ray order, with the crossing between every two points (slab_crossings.glsl).
            for (int i = 1; hasPrev && i < substeps; ++i) {
                const double ts = t - (1.0 - double(i) / substeps) * fs_.step / r.c;
                LabelSample lss;
                const SeedPoint sp = seedPoint(r, ts, &lss);
                if (sp.gate.live) seedAt(r, sp.gate, sp.g, &lss, S);
                seedCrossing(r, prev, sp, S);
                prev = sp;
            }
            seedAt(r, cur.gate, g, &ls, S);
            if (hasPrev) seedCrossing(r, prev, cur, S);
            prev = cur;
            hasPrev = crossings;
            // Without crossings, seed sub-samples around the sample, inside the ray's segment.
            for (int i = 0; !crossings && i < substeps && substeps > 1; ++i) {
                const double off = (i + 0.5) / substeps - 0.5;
                if (std::fabs(off) < kSubstepCentre || (k == r.k0 && off < 0) || (k == r.k1 && off > 0)) continue;
                const double ts = t + off * fs_.step / r.c;
                const glm::dvec3 ps = r.oTex + ts * r.dTex;
                const double fsv = sample_(ps);
                const LabelSample lss = labels_(ps);
                const SeedGate gate = seedGate(fsv, labelled(scene_.transferFunction.evaluate(fsv), lss).a,
                                               r.oWorld + ts * r.dWorld,
                                               cutWeight(ps, r.oEye + ts * r.dEye));
                if (gate.live) seedAt(r, gate, gradientAt(ps), &lss, S);
            }
        }
        if (I.a >= plan_.termination) break;
    }
    color_[pi] = I;
}

void CpuFrame::slabPass(int kBegin, int kEnd) {
    parallelFor(h_, threads_, [&](int y) {
        for (int x = 0; x < w_; ++x) rayChunk(std::size_t(y) * w_ + x, kBegin, kEnd);
    });
}

// A reduced field (a reference size, half resolution; HaloFieldLayout): seeds reduced by the
// box filter over each field pixel (reduceSeeds; a max grows with the number of noisy
// sub-pixel seeds; docs/halo-pipeline.md), the field read back
// bilinearly at each frame pixel's centre (clamped at the edges).
void CpuFrame::generation() {
    const HaloFieldLayout& layout = plan_.field;
    const int fq = layout.scaleQ64, fw = layout.width, fh = layout.height;
    if (fq != 64) reduceSeeds();
    for (int j = 0; j < nc_; ++j) {
        if (!plan_.halos[j].active) continue;
        std::vector<double> s(std::size_t(fw) * fh);
        for (std::size_t q = 0; q < s.size(); ++q) s[q] = fq == 64 ? seed_[q * nc_ + j] : reducedSeed_[q * nc_ + j];
        const std::vector<double> hf = generateHaloFieldCpu(s, fw, fh, layout.passes, plan_.halos[j].spread, layout.stepScale);
        if (fq == 64) {
            for (std::size_t i = 0; i < np_; ++i) field_[i * nc_ + j] = hf[i];
            continue;
        }
        for (int y = 0; y < h_; ++y)
            for (int x = 0; x < w_; ++x) field_[(std::size_t(y) * w_ + x) * nc_ + j] = bilinearField(hf, x, y);
    }
    // The depth window: a field waits `lag` generations, then is masked by the seeds of then.
    pending_.emplace_back(field_, generations_);  // generation g follows chunk g
    if (int(pending_.size()) > plan_.lag) {
        updateOldest();
        pending_.pop_front();
    }
    ++generations_;
}

// The seeds of a reduced field: the exact box filter of the frame's over each field pixel
// (fieldOverlapQ64: a frame pixel counts in every field pixel it overlaps, by the overlap),
// divided by the weight inside the frame (the last field pixel may reach past it), once a
// generation; the field and the update's mask both use them.
void CpuFrame::reduceSeeds() {
    const HaloFieldLayout& layout = plan_.field;
    const int q = layout.scaleQ64;
    reducedSeed_.assign(std::size_t(layout.width) * layout.height * nc_, 0.0);
    std::vector<double> sum(nc_);
    for (int fy = 0; fy < layout.height; ++fy)
        for (int fx = 0; fx < layout.width; ++fx) {
            std::fill(sum.begin(), sum.end(), 0.0);
            double weight = 0;
            for (int y = firstFramePixelOf(fy, q); y <= std::min(h_ - 1, lastFramePixelOf(fy, q)); ++y)
                for (int x = firstFramePixelOf(fx, q); x <= std::min(w_ - 1, lastFramePixelOf(fx, q)); ++x) {
                    const double w = double(fieldOverlapQ64(y, fy, q)) * fieldOverlapQ64(x, fx, q);
                    for (int j = 0; j < nc_; ++j) sum[std::size_t(j)] += w * seed_[(std::size_t(y) * w_ + x) * nc_ + j];
                    weight += w;
                }
            const std::size_t r = std::size_t(fy) * layout.width + fx;
            for (int j = 0; j < nc_; ++j) reducedSeed_[r * nc_ + j] = sum[std::size_t(j)] / std::max(weight, 1.0);
        }
}

// A reduced field is masked by the mean seeds of the generation just run (reduceSeeds), read
// bilinearly; a full one by the seeds themselves.
void CpuFrame::update(const std::vector<double>& fieldIn, int chunk) {
    const int q = plan_.field.scaleQ64;
    const HaloValues fade = plan_.depthFadeStrengths(chunk), farMix = plan_.depthFadeColorMixes(chunk);
    std::vector<double> accNew(np_ * nc_);
    for (std::size_t i = 0; i < np_; ++i) {
        const int px = int(i % std::size_t(w_)), py = int(i / std::size_t(w_));
        for (int j = 0; j < nc_; ++j) {
            const std::size_t c = i * nc_ + j;
            const double mask = q == 64 ? seedMask(px, py, j) : bilinearField(reducedSeed_, px, py, nc_, j);
            accNew[c] = plan_.halos[j].active ? std::max(acc_[c], fade[j] * fieldIn[c] * (1.0 - mask)) : acc_[c];
        }
    }
    for (std::size_t i = 0; i < np_; ++i) {
        const int px = int(i % std::size_t(w_)), py = int(i / std::size_t(w_));
        double depth = 0.0;  // optical depth of the channels' increases, and its colour-weighted sum
        glm::dvec3 rgbDepth(0.0);
        for (int j = 0; j < nc_; ++j) {
            const HaloChannel& h = plan_.halos[j];
            if (!h.active || !h.emissive) continue;
            const double aOld = acc_[i * nc_ + j], aNew = accNew[i * nc_ + j];
            const bool filter = filtered(j);
            const double pOld = profile(j, aOld, filter ? footprint(acc_, px, py, j) : 0.0).a;
            glm::dvec4 mNew = profile(j, aNew, filter ? footprint(accNew, px, py, j) : 0.0);
            const glm::dvec3 rgb = glm::mix(glm::dvec3(mNew), h.params.depthFade.farColor, farMix[j]);
            mNew = glm::dvec4(rgb, mNew.a);
            if (!(mNew.a > pOld)) continue;
            const double s = -std::log(std::max((1.0 - mNew.a) / (1.0 - pOld), kEmissiveMixMinKeep));
            depth += s;
            rgbDepth += s * glm::dvec3(mNew);
        }
        if (!(depth > 0.0)) continue;
        glm::dvec4& I = color_[i];
        const double t = (1.0 - I.a) * (1.0 - std::exp(-depth));
        I += glm::dvec4(rgbDepth / depth * t, t);
    }
    acc_ = std::move(accNew);
}

Image CpuFrame::finalPass() const {
    Image out(w_, h_);
    const glm::dvec4 bg = rs_.background;
    for (std::size_t i = 0; i < np_; ++i) {
        glm::dvec4 I = color_[i];
        if (!rs_.transparentBackground) {
            const double t = 1.0 - I.a;
            I += glm::dvec4(glm::dvec3(bg) * bg.a * t, bg.a * t);
        }
        for (int k = 0; k < 4; ++k) out.pixels[i * 4 + k] = float(I[k]);
    }
    return out;
}

Image CpuFrame::run(const CpuRenderOptions& options, CpuFrameBuffers* buffers) {
    for (int g = 0; g < plan_.chunks; ++g) {
        if (options.progress && !options.progress(double(g) / plan_.chunks)) throw Cancelled();
        if (g > 0 && plan_.anyHalo()) generation();
        slabPass(plan_.chunkFirst(g), plan_.chunkLast(g));
    }
    if (plan_.emissiveMask) {
        generation();
        for (; !pending_.empty(); pending_.pop_front()) updateOldest();
    }
    Image out = finalPass();
    if (buffers) {
        // Group by group, 4 channels a pixel (the layers of the GL images).
        auto flat = [&](const std::vector<double>& v) {
            std::vector<double> o(np_ * nc_);
            for (int g = 0; g < plan_.groups; ++g)
                for (std::size_t i = 0; i < np_; ++i)
                    for (int k = 0; k < kHaloGroupSize; ++k)
                        o[(std::size_t(g) * np_ + i) * kHaloGroupSize + k] = v[i * nc_ + g * kHaloGroupSize + k];
            return o;
        };
        buffers->groups = plan_.groups;
        buffers->lastSeed = flat(seed_);
        buffers->lastField = flat(field_);
        buffers->accumulated = flat(acc_);
        buffers->generations += generations_;
    }
    return out;
}

} // namespace

Image renderCpuReference(const Volume& volume, const Scene& scene, int width, int height,
                         const CpuRenderOptions& options, CpuFrameBuffers* buffers) {
    const int k = options.supersample;
    if (k < 1 || k > 4) throw RenderError("supersample " + std::to_string(k) + " is not 1 to 4");
    if (k > 1 && !options.window.whole()) throw RenderError("a window of a larger image cannot be supersampled");
    CpuFrame frame(volume, scene, width * k, height * k, options);
    const Image img = frame.run(options, buffers);
    return k > 1 ? boxDownsample(img, k) : img;
}

} // namespace halo
