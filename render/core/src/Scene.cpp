#include "halo/Scene.h"

#include "halo/Smoothing.h"
#include "halo/Strings.h"
#include "halo/Volume.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace halo {

int Scene::activeHaloCount() const {
    int n = 0;
    for (std::size_t j = 0; j < halos.size() && j < std::size_t(kMaxHalos); ++j)
        if (halos[j].draws()) ++n;
    return n;
}

namespace {
// Normalised value below which `fraction` of the voxels lie, from the histogram.
double histogramQuantile(const Volume& v, double fraction) {
    const auto& h = v.histogram();
    std::uint64_t total = 0;
    for (auto c : h) total += c;
    if (total == 0) return 0.5;
    std::uint64_t acc = 0;
    for (std::size_t b = 0; b < h.size(); ++b) {
        acc += h[b];
        if (double(acc) >= fraction * double(total)) return (b + 0.5) / double(h.size());
    }
    return 1.0;
}

// Otsu's threshold (N. Otsu, "A threshold selection method from gray-level histograms", IEEE
// Trans. SMC 9(1), 1979): the normalised value that splits the histogram into the two classes of
// largest between-class variance; for a scan, the background (air, noise) against the object.
double otsuThreshold(const Volume& v) {
    const auto& h = v.histogram();
    double total = 0, sum = 0;
    for (std::size_t b = 0; b < h.size(); ++b) total += double(h[b]), sum += double(b) * double(h[b]);
    if (total == 0) return 0.5;
    std::vector<double> between(h.size(), -1.0);
    double w0 = 0, sum0 = 0, best = 0;
    for (std::size_t b = 0; b + 1 < h.size(); ++b) {
        w0 += double(h[b]);
        sum0 += double(b) * double(h[b]);
        const double w1 = total - w0;
        if (w0 == 0 || w1 == 0) continue;
        const double m0 = sum0 / w0, m1 = (sum - sum0) / w1;
        between[b] = w0 * w1 * (m0 - m1) * (m0 - m1);
        best = std::max(best, between[b]);
    }
    // Where empty bins separate the classes every split between them is as good: the middle.
    std::size_t first = h.size(), last = 0;
    for (std::size_t b = 0; b < h.size(); ++b)
        if (between[b] >= best * (1.0 - 1e-9) && best > 0) first = std::min(first, b), last = b;
    if (first > last) return 0.5;
    return (0.5 * double(first + last) + 1.0) / double(h.size());  // the top of the lower class
}
} // namespace

bool holdsHounsfieldUnits(const Volume& v) {
    std::string m = v.modality;
    std::transform(m.begin(), m.end(), m.begin(), [](unsigned char c) { return std::toupper(c); });
    return m == "CT" && v.minValue() <= -500.0 && v.maxValue() > 200.0;
}

namespace {
// A CT in Hounsfield units (the scale's fixed points: air -1000, fat about -100, water 0, soft
// tissue +20 to +80, bone from about +300, cortical bone above +1000): air and the lungs
// transparent, skin a faint veil, soft tissue fainter, bone white and opaque.
ColorRamp hounsfieldTransferFunction(const Volume& v) {
    const double lo = v.minValue(), span = std::max(v.maxValue() - lo, 1e-9);
    struct P { double hu; glm::dvec4 rgba; };
    const P points[] = {{-1000, {0, 0, 0, 0}},         {-400, {0.9, 0.65, 0.55, 0.0}},
                        {-120, {0.95, 0.72, 0.62, 0.0}}, {-40, {0.95, 0.72, 0.62, 0.025}},
                        {60, {0.85, 0.45, 0.4, 0.01}},   {180, {0.9, 0.8, 0.7, 0.0}},
                        {350, {1.0, 0.96, 0.88, 0.55}},  {1000, {1.0, 0.99, 0.96, 0.95}},
                        {3000, {1.0, 1.0, 1.0, 1.0}}};
    std::vector<std::pair<double, glm::dvec4>> pts;
    for (const P& p : points) {
        const double t = (p.hu - lo) / span;
        if (t <= 0.0 && !pts.empty()) pts.clear();  // only the last point at or below the minimum
        pts.emplace_back(std::clamp(t, 0.0, 1.0), p.rgba);
        if (t >= 1.0) break;
    }
    std::vector<ColorPoint> out;
    for (const auto& [t, c] : pts)
        if (out.empty() || t > out.back().pos) out.push_back({t, c});
    return ColorRamp(out);
}
} // namespace

bool looksLikeMr(const Volume& v) {
    const std::string m = text::lower(v.modality);
    if (m == "mr") return true;
    if (!m.empty() || v.minValue() < 0) return false;
    // No modality: NIfTI, Analyze and MetaImage files are neuroimaging's (MR in the main; a CT in
    // them holds Hounsfield units, below 0).
    for (const char* e : {".nii", ".nii.gz", ".hdr", ".hdr.gz", ".mha", ".mhd"})
        if (text::endsWith(v.source, e)) return true;
    return false;
}

ColorRamp defaultTransferFunction(const Volume& v) {
    if (holdsHounsfieldUnits(v)) return hounsfieldTransferFunction(v);
    if (v.source == "demo") {
        // The phantom's values (DemoVolume.cpp, of 4000): air 0, CSF 0.31, soft tissue 0.325,
        // brain 0.355-0.365, vessels 0.5, diploe 0.625, bone 0.75: a thin veil of skin, red
        // vessels, white bone.
        return ColorRamp({{0.00, {0.0, 0.0, 0.0, 0.0}},
                          {0.28, {0.9, 0.6, 0.5, 0.0}},
                          {0.32, {0.95, 0.72, 0.62, 0.018}},
                          {0.34, {0.95, 0.72, 0.62, 0.0}},
                          {0.43, {0.8, 0.15, 0.12, 0.0}},
                          {0.5, {0.85, 0.18, 0.15, 0.14}},
                          {0.57, {0.9, 0.85, 0.75, 0.0}},
                          {0.66, {1.0, 0.97, 0.9, 0.6}},
                          {0.75, {1.0, 0.98, 0.94, 0.95}},
                          {1.00, {1.0, 1.0, 1.0, 1.0}}});
    }
    const double otsu = otsuThreshold(v);
    if (looksLikeMr(v)) {
        // An MR: no value scale to go by, but the object against the background is clear (Otsu):
        // its surface opaque (the skin of a head, the surface of a skull-stripped brain), so the
        // figure shows a shape rather than the texture of soft tissue seen through a veil (whose
        // every fold a contour halo would outline).
        const double t = std::clamp(otsu, 0.02, 0.8);
        const double w = std::clamp(0.5 * t, 0.02, 0.12);  // the ramp up to the surface's opacity
        return ColorRamp({{0.0, {0, 0, 0, 0}},
                          {t, {0.93, 0.74, 0.64, 0.0}},
                          {t + w, {0.93, 0.76, 0.67, 0.85}},
                          {1.0, {1.0, 0.96, 0.92, 0.95}}});
    }
    // Generic: transparent up to the value most voxels (air, background) have, then a soft
    // tissue band and an opaque top.
    // Most voxels of a scan are air or background: start above their values and noise, and
    // above Otsu's split of background and object (noisy air, as around the walnut CT).
    const double bg = std::clamp(std::max(histogramQuantile(v, 0.6) + 0.08, otsu), 0.05, 0.8);
    const double hi = std::clamp(histogramQuantile(v, 0.995), bg + 0.05, 1.0);
    const double mid = 0.5 * (bg + hi);
    return ColorRamp({{0.0, {0, 0, 0, 0}},
                      {bg, {0.9, 0.65, 0.55, 0.0}},
                      {bg + 0.3 * (hi - bg), {0.92, 0.7, 0.6, 0.03}},
                      {mid, {0.95, 0.85, 0.75, 0.05}},
                      {hi, {1.0, 1.0, 0.97, 0.9}},
                      {1.0, {1.0, 1.0, 1.0, 1.0}}});
}

Scene defaultScene(const Volume& v) {
    Scene s;
    if (v.source == "demo") {
        s.volume.builtin = "demo";
        s.volume.demoSize = v.dims().x;
    } else {
        s.volume.builtin.clear();
        s.volume.path = v.source;
    }
    s.transferFunction = defaultTransferFunction(v);
    s.camera.setStandardView(StandardView::Anterior, v.extent(), sceneAxes(s, v));
    return s;
}

double autoGradientScale(const Volume& v) {
    const glm::ivec3 d = v.dims();
    if (d.x < 3 && d.y < 3 && d.z < 3) return 1.0;
    // Subsample to about 2M gradient evaluations.
    const double n = double(d.x) * d.y * d.z;
    const int stride = std::max(1, static_cast<int>(std::cbrt(n / 2.0e6)));
    const glm::dvec3 sp = v.spacing();
    const double unit = v.unitLength();
    constexpr int kBins = 8192;
    constexpr double kMaxG = 2.0;
    std::vector<std::uint64_t> hist(kBins, 0);
    std::uint64_t count = 0;
    auto at = [&](int i, int j, int k) {
        i = std::clamp(i, 0, d.x - 1);
        j = std::clamp(j, 0, d.y - 1);
        k = std::clamp(k, 0, d.z - 1);
        return v.normalizedAt(i, j, k);
    };
    for (int k = 0; k < d.z; k += stride)
        for (int j = 0; j < d.y; j += stride)
            for (int i = 0; i < d.x; i += stride) {
                const double gx = (at(i + 1, j, k) - at(i - 1, j, k)) / (2 * sp.x) * unit;
                const double gy = (at(i, j + 1, k) - at(i, j - 1, k)) / (2 * sp.y) * unit;
                const double gz = (at(i, j, k + 1) - at(i, j, k - 1)) / (2 * sp.z) * unit;
                const double g = std::sqrt(gx * gx + gy * gy + gz * gz);
                hist[std::min(kBins - 1, static_cast<int>(g / kMaxG * kBins))]++;
                ++count;
            }
    // The strong edges of a scan (skin/air, bone) are the top percent or so of the voxels; put
    // the soft threshold (scaled gradient = 1) at half of the 99th percentile so they seed and
    // the noise of homogeneous tissue (far below) does not.
    std::uint64_t acc = 0;
    double q = 0;
    for (int b = 0; b < kBins; ++b) {
        acc += hist[b];
        if (double(acc) >= 0.99 * double(count)) { q = (b + 0.5) / kBins * kMaxG; break; }
    }
    if (!(q > 1e-6)) return 1.0;
    return 2.0 / q;
}

HaloLag haloLag(const HaloSharedSettings& s, double sampleDistance, int m) {
    if (!(s.depthWindow > 0) || !(sampleDistance > 0) || m < 1) return {};
    const double L = std::min(256.0, s.depthWindow / (sampleDistance * m) - 0.5);
    if (!(L > 1e-9)) return {};
    const int g = static_cast<int>(std::ceil(L - 1e-9));
    return {g, std::clamp(g - L, 0.0, 1.0)};
}

bool parseOrientation(const std::string& code, glm::dmat3& out) {
    if (code.size() != 3) return false;
    bool used[3] = {false, false, false};
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 d(0);
        switch (code[a]) {
        case 'L': case 'l': d = {1, 0, 0}; break;
        case 'R': case 'r': d = {-1, 0, 0}; break;
        case 'P': case 'p': d = {0, 1, 0}; break;
        case 'A': case 'a': d = {0, -1, 0}; break;
        case 'S': case 's': d = {0, 0, 1}; break;
        case 'I': case 'i': d = {0, 0, -1}; break;
        default: return false;
        }
        const int axis = d.x != 0 ? 0 : d.y != 0 ? 1 : 2;
        if (used[axis]) return false;
        used[axis] = true;
        out[a] = d;
    }
    return true;
}

glm::dmat3 sceneAxes(const Scene& s, const Volume& v) {
    glm::dmat3 m;
    if (!s.volume.orientation.empty() && parseOrientation(s.volume.orientation, m)) return m;
    return v.displayAxes();
}

const char* figureCornerName(FigureCorner c) {
    switch (c) {
    case FigureCorner::BottomLeft: return "bottom-left";
    case FigureCorner::BottomRight: return "bottom-right";
    case FigureCorner::TopLeft: return "top-left";
    case FigureCorner::TopRight: return "top-right";
    case FigureCorner::Auto: break;
    }
    return "auto";
}

bool parseFigureCorner(const std::string& name, FigureCorner& out) {
    for (FigureCorner c : {FigureCorner::Auto, FigureCorner::BottomLeft, FigureCorner::BottomRight, FigureCorner::TopLeft,
                           FigureCorner::TopRight})
        if (name == figureCornerName(c)) { out = c; return true; }
    return false;
}

bool sceneOrientationKnown(const Scene& s, const Volume& v) {
    glm::dmat3 m;
    return (!s.volume.orientation.empty() && parseOrientation(s.volume.orientation, m)) || v.orientationKnown;
}

namespace {

/// The side of the patient (world, LPS) the eye is on in a standard view, from the camera itself.
glm::dvec3 eyeSide(StandardView view) {
    Camera c;
    c.setStandardView(view, glm::dvec3(1));
    return c.rotation * glm::dvec3(0, 0, 1);
}

int dominantComponent(const glm::dvec3& d) {
    int a = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(d[i]) > std::abs(d[a])) a = i;
    return a;
}

} // namespace

std::optional<std::string> orientationFromViews(const glm::dmat3& currentAxes, StandardView front, StandardView top) {
    // The face is on the eye's side of the front view, the top of the head on the top view's:
    // those world directions, taken back through the axes shown now, are index directions.
    const glm::dmat3 toIndex = glm::inverse(currentAxes);
    const glm::dvec3 anterior = toIndex * eyeSide(front), superior = toIndex * eyeSide(top);
    const int ia = dominantComponent(anterior), is = dominantComponent(superior);
    if (ia == is) return std::nullopt;
    const int ir = 3 - ia - is;
    glm::dmat3 t(0.0);
    t[ia] = glm::dvec3(0, anterior[ia] > 0 ? -1 : 1, 0);  // +index towards the face: A (LPS -y)
    t[is] = glm::dvec3(0, 0, superior[is] > 0 ? 1 : -1);
    const glm::dvec3 shown = currentAxes[ir];
    double lr = 1;
    if (dominantComponent(shown) == 0) lr = shown.x > 0 ? 1 : -1;
    else {
        t[ir] = glm::dvec3(1, 0, 0);
        if ((glm::determinant(t) > 0) != (glm::determinant(currentAxes) > 0)) lr = -1;
    }
    t[ir] = glm::dvec3(lr, 0, 0);
    std::string code;
    for (int c = 0; c < 3; ++c) {
        const int a = dominantComponent(t[c]);
        code += t[c][a] > 0 ? "LPS"[a] : "RAI"[a];
    }
    return code;
}

} // namespace halo

namespace halo {

double autoGradientSmoothing(const Volume& v) {
    const glm::dvec3 sp = v.spacing();
    return std::min(0.75 * std::max({sp.x, sp.y, sp.z}), 2.0 * std::min({sp.x, sp.y, sp.z}));
}

glm::dvec3 gradientSmoothingSigma(const RenderSettings& rs, const Volume& v) {
    const double mm = rs.gradientSmoothing < 0 ? autoGradientSmoothing(v) : rs.gradientSmoothing;
    if (!(mm > 0)) return glm::dvec3(0);
    glm::dvec3 s = mm / v.spacing();
    for (int a = 0; a < 3; ++a)
        if (s[a] < kMinSmoothingSigma || v.dims()[a] < 2) s[a] = 0;
    return s;
}

bool cubicSlices(const RenderSettings& rs) { return rs.reconstruction == Reconstruction::CubicSlices; }
bool smoothReconstruction(const RenderSettings& rs) { return rs.reconstruction == Reconstruction::Smooth; }

int cubicSliceAxis(const Volume& v) {
    const glm::dvec3 sp = v.spacing();
    if (sp.z >= sp.x && sp.z >= sp.y) return 2;
    return sp.y >= sp.x ? 1 : 0;
}

double voxelPixels(const Camera& c, const Volume& v, int width, int height) {
    const double shorter = std::min(width, height);
    const double mm = c.projection == Projection::Orthographic ? c.orthoHeight
                                                                : 2.0 * c.distance * std::tan(glm::radians(c.fovYDeg) / 2.0);
    const glm::dvec3 sp = v.spacing();
    return mm > 0 ? std::min({sp.x, sp.y, sp.z}) * shorter / mm : 0.0;
}

Reconstruction resolveExportReconstruction(Reconstruction r, const Volume& v, double voxelPx) {
    if (r != Reconstruction::Auto) return r;
    if (voxelPx >= kSmoothVoxelPixels) return Reconstruction::Smooth;
    // The slice axis's spacing against the larger of the other two (the in-plane pixel spacing):
    // a scan coarse in-plane and fine across (the quarter head's 3.2 x 3.2 x 1.5) has no slice
    // axis, and Catmull-Rom along one in-plane axis would smooth it one way only.
    const int a = cubicSliceAxis(v);
    const glm::dvec3 sp = v.spacing();
    const double other = std::max(sp[(a + 1) % 3], sp[(a + 2) % 3]);
    return other > 0 && sp[a] >= kCubicSlicesAnisotropy * other ? Reconstruction::Smooth : Reconstruction::Linear;
}

int exportSupersample(const Scene& scene, int width, int height) {
    const int ref = scene.haloSettings.referenceSize;
    if (scene.halos.empty() || ref <= 0 || std::min(width, height) >= ref) return 1;
    return kMaxExportSupersample;
}

const char* reconstructionName(Reconstruction r) {
    switch (r) {
    case Reconstruction::Linear: return "linear";
    case Reconstruction::CubicSlices: return "cubic-slices";
    case Reconstruction::Smooth: return "smooth";
    default: return "auto";
    }
}

bool parseReconstruction(const std::string& s, Reconstruction& r) {
    for (Reconstruction c : {Reconstruction::Auto, Reconstruction::Linear, Reconstruction::CubicSlices, Reconstruction::Smooth})
        if (s == reconstructionName(c)) { r = c; return true; }
    return false;
}

} // namespace halo
