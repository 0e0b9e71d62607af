// CPU reference renderer in double precision. Independent of the GL path except for the shared
// definition of where samples lie (FrameSetup) and the parameters (Scene).
//
// Decisions where the paper is silent (listed with their tests in docs/halo-pipeline.md),
// mirrored in shaders/slab.frag and shaders/halo_*.frag:
// - Seed: s = clamp(h_v h_d h_p min(K, (g |grad f|)^alpha (1 - |n.v|)^beta), 0, 1), Section 3.1
//   with the edge term capped at K = kSeedEdgeCap (16). With alpha = 32 the edge term is huge
//   on strong edges, so seeds are close to binary and an influence of 1/K or more gives a full
//   seed (fractional seeds would alias into rings with slice sampling). Without the cap the seed
//   would jump from 0 to 1 as h_v leaves 0, so the smallest change of a data value at the edge of
//   a value-influence ramp would switch a whole halo on or off; with it the seed fades in over
//   h in [0, 1/K].
// - Which exponent is which (the scan lost the symbols): the templates use alpha = 0.125 on the
//   gradient and beta = 32 on the contour term. Seeds then lie at contours only (where the ray
//   grazes a surface), as the paper says they must; the literal reading (32 on the gradient)
//   seeds every face the viewer sees in a thin shell that slices sample unevenly, which drew
//   stripes (stripe measure against the converged render on the CT head at 384^2: 21.4/255
//   with it, 5.6 with the contour reading, 4.3 without halos) and outlined the head rest and the
//   volume's box. Both stay per-halo parameters (docs/halo-pipeline.md).
// - Seed samples per slice (RenderSettings::seedSubsteps, 3 by default): the seed is also
//   evaluated at offsets (i + 0.5)/n - 0.5 of a slice step around each sample (the centre is the
//   sample itself for odd n); the first and last slice of a ray keep to their inner half so no
//   seed sample lies outside the clipped segment. Thin contours between slices are found
//   without the colour's cost of a smaller sample distance (frame 1.27x, CT head 512^2).
// - Seeds accumulate by max, and S is not cleared after a generation: it holds the seeds of
//   everything in front of the current slice. The paper (Section 4) accumulates the seeds of M
//   slices by blending "so no features will be missed; only if M is chosen too high, some depth
//   accuracy is sacrificed" and never says to clear S. Clearing it per generation makes each
//   slab's cross-section of a smooth surface (an annulus) seed its own halo, which darkens the
//   surface itself in concentric rings and makes the halo's shape depend on M and on the sample
//   distance. Cumulative seeds put halos at the silhouettes of what lies in front, and M only
//   changes the depth at which a halo takes effect. Max (not add-and-clamp): a surface met by
//   several slices seeds once, so the seed does not grow with 1/sample distance.
// - H0 = |(S(x+1)-S(x-1), S(y+1)-S(y-1))| clamped to [0,1] (edge pixels replicate): a hard 0->1
//   seed edge gives exactly 1. Spreading reads 0 outside the image.
// - Depth window: a halo field generated from the seeds in front of slice k is applied only
//   after a further window W (HaloSharedSettings::depthWindow, voxels) of slices, masked by
//   (1 - S) with S the cumulative seeds at that time. Halos so lie outside their objects (the
//   paper: "halos are located outside of objects, while halo seeds lie within other
//   structures"), and a smooth surface that goes on growing in image space as the slices
//   advance (a face, a skull seen from the front) masks the halo of its own growing outline
//   instead of drawing it as rings of equal depth; where a structure really ends (a depth
//   discontinuity deeper than W) its halo shows. The window is counted in depth, not in
//   generations, so it is the same whatever M and the sample distance.
// - Every halo channel keeps a running max A of its generated fields. Occlusive halos map A
//   (the paper's occlusion image O). Emissive halos composite, at each generation, only the
//   increase from profile(A_old) to profile(A_new): the opacity a ray receives from a halo is
//   then that of the largest field it crossed, whatever M and the sample distance, instead of
//   growing with the number of generations. Emissive halos are composited right after the
//   chunk whose seeds made them (behind their structure) and after the last chunk.
// - Occlusive halos tint shaded sample colours: c = mix(c, c_h, a_h); opacity unchanged.
// - h_d where the projected normal vanishes: the mean of h_d. No normal (|grad f| below
//   kGradientEpsilon): no shading and |n.v| = 1 for the contour term.
// - h_p transition 0 is a hard edge (inside when distance <= radius); otherwise smoothstep.
// - Early ray termination only when no halo is active, since hidden structures still seed halos.
#include "halo/CpuReference.h"

#include "halo/Error.h"
#include "halo/FrameSetup.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

#include <algorithm>
#include <atomic>
#include <deque>
#include <cmath>
#include <numbers>
#include <thread>

namespace halo {

namespace {

struct HaloEval {
    bool active = false;
    bool emissive = true;
    bool linked = false;
    Curve hv;
    AngularFunction hd;
    double hdMean = 1;
    FocusRegion focus;
    double alpha = 0, beta = 0, gradScale = 1, spread = 0, opacityScale = 1;
    ColorRamp profile;
};

glm::dvec4 mapProfile(const HaloEval& h, double t) {
    if (!(t > 0)) return glm::dvec4(0);
    glm::dvec4 c = h.profile.evaluate(std::min(t, 1.0));
    c.a = std::clamp(c.a * h.opacityScale * std::min(1.0, t * kProfileFade), 0.0, 1.0);
    return c;
}

double focusWeight(const FocusRegion& f, const glm::dvec3& pWorld) {
    if (!f.enabled) return 1.0;
    const double r = glm::length(pWorld - f.point);
    if (!(f.transition > 0)) return r <= f.radius ? 1.0 : 0.0;
    const double t = std::clamp((r - f.radius) / f.transition, 0.0, 1.0);
    return 1.0 - t * t * (3.0 - 2.0 * t);
}

class Sampler {
public:
    explicit Sampler(const Volume& v) : d_(v.dims()), data_(v.voxelCount()) {
        for (int k = 0; k < d_.z; ++k)
            for (int j = 0; j < d_.y; ++j)
                for (int i = 0; i < d_.x; ++i) data_[idx(i, j, k)] = v.normalizedAt(i, j, k);
    }
    // Trilinear with clamp-to-edge on texture coordinates, like GL_LINEAR + GL_CLAMP_TO_EDGE.
    double operator()(glm::dvec3 t) const {
        const glm::dvec3 u = t * glm::dvec3(d_) - 0.5;
        const glm::dvec3 f = glm::floor(u);
        const glm::dvec3 w = u - f;
        const glm::ivec3 i0(f);
        double r = 0;
        for (int c = 0; c < 8; ++c) {
            const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
            const int x = std::clamp(i0.x + dx, 0, d_.x - 1), y = std::clamp(i0.y + dy, 0, d_.y - 1),
                      z = std::clamp(i0.z + dz, 0, d_.z - 1);
            const double wt = (dx ? w.x : 1 - w.x) * (dy ? w.y : 1 - w.y) * (dz ? w.z : 1 - w.z);
            r += wt * data_[idx(x, y, z)];
        }
        return r;
    }

private:
    std::size_t idx(int i, int j, int k) const {
        return std::size_t(i) + std::size_t(d_.x) * (std::size_t(j) + std::size_t(d_.y) * k);
    }
    glm::ivec3 d_;
    std::vector<double> data_;
};

template <class F> void parallelRows(int height, int threads, F&& fn) {
    std::atomic<int> next{0};
    auto worker = [&] {
        for (int y; (y = next.fetch_add(1)) < height;) fn(y);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& th : pool) th.join();
}

} // namespace

namespace {
// One spreading pass (Section 3.2): F = 3x3 Gaussian of `cur` with taps k pixels apart (0
// outside the image), then out = d F + (1 - d F) base.
void spreadPass(const std::vector<double>& cur, const std::vector<double>& base, std::vector<double>& out,
                int w, int h, int k, double spread) {
    const double wts[3] = {0.25, 0.5, 0.25};  // 1 2 1 / 4; the outer product is the /16 kernel
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double f = 0;
            for (int v = -1; v <= 1; ++v)
                for (int u = -1; u <= 1; ++u) {
                    const int xx = x + k * u, yy = y + k * v;
                    if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                    f += wts[u + 1] * wts[v + 1] * cur[std::size_t(yy) * w + xx];
                }
            const double df = spread * f;
            out[std::size_t(y) * w + x] = df + (1.0 - df) * base[std::size_t(y) * w + x];
        }
}

std::vector<double> spreadAll(std::vector<double> base, int w, int h, int passes, double spread) {
    std::vector<double> cur = base, nxt(base.size());
    for (int i = 1; i <= passes; ++i) {
        spreadPass(cur, base, nxt, w, h, 1 << std::max(0, passes - i), spread);
        std::swap(cur, nxt);
    }
    return cur;
}
} // namespace

std::vector<double> generateHaloFieldCpu(const std::vector<double>& seed, int w, int h, int passes,
                                         double spread) {
    auto s = [&](int x, int y) {
        return seed[std::size_t(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1)];
    };
    std::vector<double> h0(std::size_t(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double gx = s(x + 1, y) - s(x - 1, y), gy = s(x, y + 1) - s(x, y - 1);
            h0[std::size_t(y) * w + x] = std::clamp(std::sqrt(gx * gx + gy * gy), 0.0, 1.0);
        }
    return spreadAll(std::move(h0), w, h, passes, spread);
}

std::vector<double> lowPassSeedsCpu(const std::vector<double>& seed, int w, int h, int passes,
                                    double spread) {
    return spreadAll(seed, w, h, passes, spread);
}

Image renderCpuReference(const Volume& volume, const Scene& scene, int width, int height,
                         const CpuRenderOptions& options, CpuFrameBuffers* buffers) {
    const FrameSetup fs = makeFrameSetup(scene, volume, width, height);
    const Sampler sample(volume);
    const int threads = options.threads > 0
                            ? options.threads
                            : std::max(1, int(std::thread::hardware_concurrency()));
    const RenderSettings& rs = scene.render;
    const glm::dvec3 sp = volume.spacing();
    const double unit = fs.unitLength;
    const glm::dvec3 texStep = 1.0 / glm::dvec3(fs.dims);
    const glm::dmat4 eyeToWorld = glm::inverse(fs.view);
    const glm::dmat3 worldToEye3 = glm::dmat3(fs.view);
    const double tfMaxAlpha = scene.transferFunction.maxAlpha();

    // Halo channels.
    std::array<HaloEval, kMaxHalos> halos;
    bool anyHalo = false, anyEmissive = false, anyOcclusive = false;
    double autoScale = -1;
    for (std::size_t j = 0; j < scene.halos.size() && j < std::size_t(kMaxHalos); ++j) {
        const HaloParams& p = scene.halos[j];
        HaloEval& e = halos[j];
        e.active = p.enabled && p.opacityScale > 0;
        if (!e.active) continue;
        anyHalo = true;
        e.emissive = p.type == HaloType::Emissive;
        (e.emissive ? anyEmissive : anyOcclusive) = true;
        e.linked = p.linkToTransferFunction;
        e.hv = p.valueInfluence;
        e.hd = p.directionalInfluence;
        e.hdMean = p.directionalInfluence.mean();
        e.focus = p.focus;
        e.alpha = p.alpha;
        e.beta = p.beta;
        if (p.gradientScale > 0) e.gradScale = p.gradientScale;
        else {
            if (autoScale < 0) autoScale = autoGradientScale(volume);
            e.gradScale = autoScale;
        }
        e.spread = std::clamp(p.spread, 0.0, 1.0);
        e.opacityScale = p.opacityScale;
        e.profile = p.profile;
    }
    const int M = anyHalo ? std::max(1, scene.haloSettings.slicesPerGeneration) : fs.sliceCount;
    const double termination = anyHalo ? 2.0 : rs.earlyTermination;
    const int substeps = std::clamp(rs.seedSubsteps, 1, kMaxSeedSubsteps);

    const std::size_t np = std::size_t(width) * height;
    std::vector<glm::dvec4> color(np, glm::dvec4(0));
    std::vector<glm::dvec4> seed(np, glm::dvec4(0)), acc(np, glm::dvec4(0)), field(np, glm::dvec4(0));
    struct RayInfo { glm::dvec3 oTex, dTex, oWorld, dWorld, dEye; double c, d0; int k0, k1; };
    std::vector<RayInfo> rays(np);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::dvec3 o, d;
            fs.ray(x, y, o, d);
            RayInfo& r = rays[std::size_t(y) * width + x];
            r.oTex = glm::dvec3(fs.eyeToTex * glm::dvec4(o, 1));
            r.dTex = glm::dmat3(fs.eyeToTex) * d;
            r.oWorld = glm::dvec3(eyeToWorld * glm::dvec4(o, 1));
            r.dWorld = glm::dmat3(eyeToWorld) * d;
            r.dEye = d;
            r.c = -d.z;
            r.d0 = -o.z;
            if (!fs.sliceRange(o, d, r.k0, r.k1)) { r.k0 = 1; r.k1 = 0; }
        }

    // Halo fields wait `lag` generations (the depth window) before they are applied, masked by
    // the seeds gathered meanwhile (see the decision at the top of this file).
    const int lag = haloLagGenerations(scene.haloSettings, scene.render.sampleDistance, M);
    std::deque<std::vector<glm::dvec4>> pending;
    // A reduced field is masked by the max of the seeds in each field pixel (the same mask as at
    // the reference size); a full one by the seeds themselves.
    const HaloFieldLayout maskLayout = haloFieldLayout(scene.haloSettings, width, height);
    std::vector<glm::dvec4> reducedSeed;
    auto apply = [&](const std::vector<glm::dvec4>& fieldIn) {
        const int q = maskLayout.scaleQ64;
        if (q != 64) {
            reducedSeed.assign(std::size_t(maskLayout.width) * maskLayout.height, glm::dvec4(0));
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x) {
                    glm::dvec4& r = reducedSeed[std::size_t(fieldPixelOf(y, q)) * maskLayout.width + fieldPixelOf(x, q)];
                    r = glm::max(r, seed[std::size_t(y) * width + x]);
                }
        }
        // Update: running max of the masked field; emissive increments in channel order.
        for (std::size_t i = 0; i < np; ++i) {
            const int px = int(i % std::size_t(width)), py = int(i / std::size_t(width));
            const glm::dvec4& mask = q == 64 ? seed[i]
                                             : reducedSeed[std::size_t(fieldPixelOf(py, q)) * maskLayout.width + fieldPixelOf(px, q)];
            for (int j = 0; j < kMaxHalos; ++j) {
                if (!halos[j].active) continue;
                const double aOld = acc[i][j], aNew = std::max(aOld, fieldIn[i][j] * (1.0 - mask[j]));
                acc[i][j] = aNew;
                if (!halos[j].emissive) continue;
                const double pOld = mapProfile(halos[j], aOld).a;
                const glm::dvec4 mNew = mapProfile(halos[j], aNew);
                if (!(mNew.a > pOld)) continue;
                const double inc = 1.0 - (1.0 - mNew.a) / (1.0 - pOld);
                glm::dvec4& I = color[i];
                const double t = (1.0 - I.a) * inc;
                I += glm::dvec4(glm::dvec3(mNew) * t, t);
            }
        }
    };
    // A reduced field (a reference size, half resolution; HaloFieldLayout): seeds reduced by the
    // max over the frame pixels whose centres fall in a field pixel, the field read back
    // bilinearly at each frame pixel's centre (clamped at the edges).
    const HaloFieldLayout layout = haloFieldLayout(scene.haloSettings, width, height);
    const int fq = layout.scaleQ64;
    const double fscale = layout.scale();
    const int fw = layout.width, fh = layout.height;
    const int fieldPasses = layout.passes;
    auto generate = [&] {
        for (int j = 0; j < kMaxHalos; ++j) {
            if (!halos[j].active) continue;
            std::vector<double> s(std::size_t(fw) * fh, 0.0);
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x) {
                    double& t = s[std::size_t(fieldPixelOf(y, fq)) * fw + fieldPixelOf(x, fq)];
                    t = std::max(t, seed[std::size_t(y) * width + x][j]);
                }
            const std::vector<double> hf = generateHaloFieldCpu(s, fw, fh, fieldPasses, halos[j].spread);
            if (fq == 64) {
                for (std::size_t i = 0; i < np; ++i) field[i][j] = hf[i];
                continue;
            }
            auto at = [&](int x, int y) { return hf[std::size_t(std::clamp(y, 0, fh - 1)) * fw + std::clamp(x, 0, fw - 1)]; };
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x) {
                    const double u = (x + 0.5) / fscale - 0.5, v = (y + 0.5) / fscale - 0.5;
                    const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
                    const double a = u - x0, b = v - y0;
                    field[std::size_t(y) * width + x][j] = (1 - a) * (1 - b) * at(x0, y0) + a * (1 - b) * at(x0 + 1, y0) +
                                                           (1 - a) * b * at(x0, y0 + 1) + a * b * at(x0 + 1, y0 + 1);
                }
        }
        pending.push_back(field);
        if (int(pending.size()) > lag) {
            apply(pending.front());
            pending.pop_front();
        }
        if (buffers) ++buffers->generations;
    };

    const int chunks = (fs.sliceCount + M - 1) / M;
    for (int g = 0; g < chunks; ++g) {
        if (options.progress && !options.progress(double(g) / chunks)) throw Cancelled();
        if (g > 0 && anyHalo) generate();
        const int kBegin = g * M, kEnd = std::min(fs.sliceCount, kBegin + M) - 1;
        parallelRows(height, threads, [&](int y) {
            for (int x = 0; x < width; ++x) {
                const std::size_t pi = std::size_t(y) * width + x;
                const RayInfo& r = rays[pi];
                const int ka = std::max(r.k0, kBegin), kb = std::min(r.k1, kEnd);
                glm::dvec4 I = color[pi];
                glm::dvec4 S = seed[pi];
                if (ka > kb || I.a >= termination) continue;
                // Occlusive halo colours from the accumulated field (constant over the chunk).
                std::array<glm::dvec4, kMaxHalos> occ{};
                for (int j = 0; j < kMaxHalos; ++j)
                    if (halos[j].active && !halos[j].emissive) occ[j] = mapProfile(halos[j], acc[pi][j]);
                const double seg = fs.step / r.c;
                const double expo = seg / unit;
                for (int k = ka; k <= kb; ++k) {
                    const double dk = fs.dmin + (k + 0.5) * fs.step;
                    const double t = (dk - r.d0) / r.c;
                    const glm::dvec3 p = r.oTex + t * r.dTex;
                    const double f = sample(p);
                    glm::dvec4 c = scene.transferFunction.evaluate(f);
                    const double a = 1.0 - std::pow(1.0 - std::clamp(c.a, 0.0, 1.0), expo);
                    glm::dvec3 g3;
                    for (int ax = 0; ax < 3; ++ax) {
                        glm::dvec3 e(0);
                        e[ax] = texStep[ax];
                        g3[ax] = (sample(p + e) - sample(p - e)) / (2.0 * sp[ax]) * unit;
                    }
                    g3 = fs.axes * g3;  // index axes -> world
                    const double gm = glm::length(g3);
                    const bool hasNormal = gm > kGradientEpsilon;
                    const glm::dvec3 n = hasNormal ? -g3 / gm : glm::dvec3(0);
                    glm::dvec3 rgb(c);
                    if (rs.shading && hasNormal) {
                        const double ndl = std::fabs(glm::dot(n, -r.dWorld));
                        const Lighting& L = rs.lighting;
                        rgb = glm::clamp(rgb * (L.ambient + L.diffuse * ndl) +
                                             glm::dvec3(L.specular * guardedPow(ndl, L.shininess)), 0.0, 1.0);
                    }
                    for (int j = 0; j < kMaxHalos; ++j)
                        if (halos[j].active && !halos[j].emissive)
                            rgb = glm::mix(rgb, glm::dvec3(occ[j]), occ[j].a);
                    const double w = (1.0 - I.a) * a;
                    I += glm::dvec4(rgb * w, w);
                    if (anyHalo) {
                        // The seeds at one point (value, opacity, world gradient, position).
                        auto seedAt = [&](double fv, double ca, const glm::dvec3& gw, const glm::dvec3& pw) {
                            const double gmv = glm::length(gw);
                            const bool hn = gmv > kGradientEpsilon;
                            const glm::dvec3 nv = hn ? -gw / gmv : glm::dvec3(0);
                            const double ndv = hn ? std::fabs(glm::dot(nv, r.dWorld)) : 1.0;
                            const glm::dvec3 ne = worldToEye3 * nv;
                            const double pl2 = ne.x * ne.x + ne.y * ne.y;
                            const double theta = std::atan2(ne.x, ne.y);
                            for (int j = 0; j < kMaxHalos; ++j) {
                                const HaloEval& h = halos[j];
                                if (!h.active) continue;
                                const double hv = h.linked ? (tfMaxAlpha > 0 ? ca / tfMaxAlpha : 0.0) : h.hv.evaluate(fv);
                                const double hd = hn && pl2 > kDirectionEpsilon ? h.hd.evaluate(theta) : h.hdMean;
                                const double hp = focusWeight(h.focus, pw);
                                const double edge = std::min(kSeedEdgeCap, guardedPow(gmv * h.gradScale, h.alpha) *
                                                                               guardedPow(1.0 - ndv, h.beta));
                                S[j] = std::max(S[j], std::clamp(hv * hd * hp * edge, 0.0, 1.0));
                            }
                        };
                        seedAt(f, c.a, g3, r.oWorld + t * r.dWorld);
                        // Seed sub-samples within the slice's segment (see the decision at the top).
                        for (int i = 0; i < substeps && substeps > 1; ++i) {
                            const double off = (i + 0.5) / substeps - 0.5;
                            if (std::fabs(off) < 1e-6 || (k == r.k0 && off < 0) || (k == r.k1 && off > 0)) continue;
                            const double ts = t + off * fs.step / r.c;
                            const glm::dvec3 ps = r.oTex + ts * r.dTex;
                            const double fsv = sample(ps);
                            glm::dvec3 gs;
                            for (int ax = 0; ax < 3; ++ax) {
                                glm::dvec3 e(0);
                                e[ax] = texStep[ax];
                                gs[ax] = (sample(ps + e) - sample(ps - e)) / (2.0 * sp[ax]) * unit;
                            }
                            seedAt(fsv, scene.transferFunction.evaluate(fsv).a, fs.axes * gs, r.oWorld + ts * r.dWorld);
                        }
                    }
                    if (I.a >= termination) break;
                }
                color[pi] = I;
                seed[pi] = S;
            }
        });
    }
    if (anyEmissive) {
        generate();
        for (; !pending.empty(); pending.pop_front()) apply(pending.front());
    }

    Image out(width, height);
    const glm::dvec4 bg = rs.background;
    for (std::size_t i = 0; i < np; ++i) {
        glm::dvec4 I = color[i];
        if (!rs.transparentBackground) {
            const double t = 1.0 - I.a;
            I += glm::dvec4(glm::dvec3(bg) * bg.a * t, bg.a * t);
        }
        for (int k = 0; k < 4; ++k) out.pixels[i * 4 + k] = float(I[k]);
    }
    if (buffers) {
        auto flat = [&](const std::vector<glm::dvec4>& v) {
            std::vector<double> o(np * 4);
            for (std::size_t i = 0; i < np; ++i)
                for (int k = 0; k < 4; ++k) o[i * 4 + k] = v[i][k];
            return o;
        };
        buffers->lastSeed = flat(seed);
        buffers->lastField = flat(field);
        buffers->accumulated = flat(acc);
    }
    return out;
}

} // namespace halo
