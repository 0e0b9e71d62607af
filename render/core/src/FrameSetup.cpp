#include "halo/FrameSetup.h"

#include "halo/Error.h"
#include "halo/PipelineConstants.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace halo {

FrameSetup makeFrameSetup(const Scene& scene, const Volume& volume, int width, int height,
                          const FrameWindow& window) {
    if (width < 1 || height < 1)
        throw RenderError("viewport must be at least 1x1 (got " + std::to_string(width) + "x" +
                          std::to_string(height) + ")");
    FrameSetup f;
    f.width = width;
    f.height = height;
    f.fullWidth = window.whole() ? width : window.fullWidth;
    f.fullHeight = window.whole() ? height : window.fullHeight;
    f.offsetX = window.whole() ? 0 : window.x;
    f.offsetY = window.whole() ? 0 : window.y;
    if (f.offsetX < 0 || f.offsetY < 0 || f.offsetX + width > f.fullWidth || f.offsetY + height > f.fullHeight)
        throw RenderError("tile " + std::to_string(width) + "x" + std::to_string(height) + " at (" +
                          std::to_string(f.offsetX) + ", " + std::to_string(f.offsetY) + ") lies outside the " +
                          std::to_string(f.fullWidth) + "x" + std::to_string(f.fullHeight) + " image");
    f.dims = volume.dims();
    f.extent = volume.extent();
    f.unitLength = volume.unitLength();
    f.axes = sceneAxes(scene, volume);
    f.perspective = scene.camera.projection == Projection::Perspective;
    f.aspect = double(f.fullWidth) / double(f.fullHeight);
    // The camera's field of view and orthographic size span the shorter image side.
    const double tall = f.aspect < 1.0 ? 1.0 / f.aspect : 1.0;
    f.tanHalfFovY = std::tan(glm::radians(std::clamp(scene.camera.fovYDeg, 1e-3, 179.0)) * 0.5) * tall;
    f.orthoHalfHeight = scene.camera.orthoHeight * 0.5 * tall;
    const double qn = glm::length(scene.camera.rotation);
    if (!(qn > 1e-12) || !std::isfinite(qn) || !(scene.camera.orthoHeight > 0) ||
        !std::isfinite(scene.camera.distance))
        throw RenderError("camera is degenerate (rotation, distance or height)");
    Camera cam = scene.camera;
    cam.rotation = cam.rotation / qn;
    f.view = cam.view();
    const glm::dmat4 eyeToWorld = glm::inverse(f.view);
    // world -> index-aligned box coordinates (axes^T), then scale and shift to [0,1]^3.
    glm::dmat4 scaleShift(1.0);
    for (int a = 0; a < 3; ++a) {
        scaleShift[a][a] = 1.0 / f.extent[a];
        scaleShift[3][a] = 0.5;
    }
    const glm::dmat4 worldToTex = scaleShift * glm::dmat4(glm::transpose(f.axes));
    f.eyeToTex = worldToTex * eyeToWorld;
    // Cutaways: the crop box narrows the clip box; planes go to eye space.
    f.clipLo = glm::clamp(scene.clipping.cropLo, 0.0, 1.0);
    f.clipHi = glm::clamp(scene.clipping.cropHi, 0.0, 1.0);
    for (const ClipPlane& p : scene.clipping.planes) {
        if (!p.enabled || !(glm::length(p.normal) > 1e-12)) continue;
        const glm::dvec3 n = glm::normalize(glm::dmat3(f.view) * p.normal);
        const glm::dvec3 q = glm::dvec3(f.view * glm::dvec4(p.point, 1.0));
        f.planesEye.emplace_back(n, glm::dot(n, q));
    }

    double dlo = std::numeric_limits<double>::infinity(), dhi = -dlo;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 p((c & 1 ? 0.5 : -0.5) * f.extent.x, (c & 2 ? 0.5 : -0.5) * f.extent.y,
                           (c & 4 ? 0.5 : -0.5) * f.extent.z);
        const double d = -(f.view * glm::dvec4(f.axes * p, 1.0)).z;
        dlo = std::min(dlo, d);
        dhi = std::max(dhi, d);
    }
    if (f.perspective) {
        const double nearest = 1e-3 * glm::length(f.extent);
        dlo = std::max(dlo, nearest);
        dhi = std::max(dhi, dlo);
    }
    const double ds = scene.render.sampleDistance;
    if (!(ds > 0) || !std::isfinite(ds)) throw RenderError("sample distance must be positive");
    f.step = ds * f.unitLength;
    f.dmin = dlo;
    const double k = std::ceil((dhi - dlo) / f.step);
    if (k > 1e6) throw RenderError("too many slices (" + std::to_string(k) + "); raise the sample distance");
    f.sliceCount = std::max(1, static_cast<int>(k));
    return f;
}

void FrameSetup::ray(int x, int y, glm::dvec3& origin, glm::dvec3& dir) const {
    rayAt(x + offsetX + 0.5, y + offsetY + 0.5, origin, dir);
}

void FrameSetup::rayAt(double px, double py, glm::dvec3& origin, glm::dvec3& dir) const {
    const double nx = px / fullWidth * 2.0 - 1.0;
    const double ny = py / fullHeight * 2.0 - 1.0;
    if (perspective) {
        origin = glm::dvec3(0);
        dir = glm::normalize(glm::dvec3(nx * tanHalfFovY * aspect, ny * tanHalfFovY, -1.0));
    } else {
        origin = glm::dvec3(nx * orthoHalfHeight * aspect, ny * orthoHalfHeight, 0.0);
        dir = glm::dvec3(0, 0, -1);
    }
}

bool FrameSetup::sliceRange(const glm::dvec3& origin, const glm::dvec3& dir, int& kFirst,
                            int& kLast) const {
    double t0 = 0, t1 = 0;
    return rayInterval(origin, dir, t0, t1) && slicesOf(origin, dir, t0, t1, kFirst, kLast);
}

bool FrameSetup::rayInterval(const glm::dvec3& origin, const glm::dvec3& dir, double& tFirst, double& tLast) const {
    const glm::dvec3 o = glm::dvec3(eyeToTex * glm::dvec4(origin, 1.0));
    const glm::dvec3 d = glm::dmat3(eyeToTex) * dir;
    double t0 = -std::numeric_limits<double>::infinity(), t1 = -t0;
    for (int a = 0; a < 3; ++a) {
        if (std::fabs(d[a]) < 1e-300) {
            if (o[a] < clipLo[a] || o[a] > clipHi[a]) return false;
            continue;
        }
        double ta = (clipLo[a] - o[a]) / d[a], tb = (clipHi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    for (const glm::dvec4& pl : planesEye) {
        const glm::dvec3 n(pl);
        const double den = glm::dot(n, dir), num = pl.w - glm::dot(n, origin);
        if (std::fabs(den) < 1e-300) {
            if (num < 0) return false;
            continue;
        }
        const double th = num / den;
        if (den > 0) t1 = std::min(t1, th);
        else t0 = std::max(t0, th);
    }
    if (!(t0 <= t1)) return false;
    tFirst = t0;
    tLast = t1;
    return true;
}

bool FrameSetup::slicesOf(const glm::dvec3& origin, const glm::dvec3& dir, double t0, double t1, int& kFirst,
                          int& kLast) const {
    const double c = -dir.z, d0 = -origin.z;
    const double a = (d0 + t0 * c - dmin) / step - 0.5;
    const double b = (d0 + t1 * c - dmin) / step - 0.5;
    kFirst = std::max(0, static_cast<int>(std::ceil(a)));
    kLast = std::min(sliceCount - 1, static_cast<int>(std::floor(b)));
    return kFirst <= kLast;
}

int fieldAlignment(int scaleQ64) { return scaleQ64 / std::gcd(scaleQ64, 64); }

HaloFieldLayout haloFieldLayout(const HaloSharedSettings& s, int width, int height, const FrameWindow& window) {
    HaloFieldLayout L;
    int n = param::kSpreadingPasses.clamp(s.spreadingPasses);  // 0 to 12, as a file may hold (was 16 here)
    int k = 64;
    const int fullW = window.whole() ? width : window.fullWidth, fullH = window.whole() ? height : window.fullHeight;
    if (s.referenceSize > 0) {
        const double ratio = double(std::min(fullW, fullH)) / double(s.referenceSize);
        if (ratio >= 1.0) k = std::clamp(int(std::lround(ratio * 64.0)), 64, 64 * 64);
        else {
            // A smaller image: less reach. Whole passes dropped down to the power of two at or
            // above the ratio, and the rest by the steps' scale (in (0.5, 1]): widths in powers
            // of two made the view at 384^2 a third wider than its export (issue 35).
            const int drop = int(std::floor(std::log2(1.0 / ratio) + 1e-9));
            L.stepScale = n > drop ? std::min(1.0, ratio * std::exp2(drop)) : 1.0;
            n = std::max(0, n - drop);
        }
    }
    if (s.halfResolution) {  // half the field's resolution, one pass fewer: about the same reach
        k *= 2;
        n = std::max(0, n - 1);
    }
    L.scaleQ64 = k;
    if (!window.whole() && (window.x % fieldAlignment(k) != 0 || window.y % fieldAlignment(k) != 0))
        throw RenderError("a tile's offset (" + std::to_string(window.x) + ", " + std::to_string(window.y) +
                          ") must be a multiple of " + std::to_string(fieldAlignment(k)) + " pixels for this halo field");
    L.width = fieldPixelOf(std::max(1, width) - 1, k) + 1;
    L.height = fieldPixelOf(std::max(1, height) - 1, k) + 1;
    L.passes = n;
    return L;
}

SpreadTaps spreadTaps(const HaloFieldLayout& layout, int pass) {
    SpreadTaps t;
    const double s = layout.step(pass);
    const int f = int(std::floor(s + 1e-9));
    const double r = std::max(0.0, s - f);
    if (r < 1e-9 || f == 0) {  // whole steps; or below a pixel, the two inner reads at the centre
        const int k = f == 0 ? 1 : f;
        const double outer = f == 0 ? kSpreadTapOuter * r : kSpreadTapOuter;
        t.count = 3;
        t.offset[0] = -k, t.offset[1] = 0, t.offset[2] = k;
        t.weight[0] = outer, t.weight[1] = 1.0 - 2.0 * outer, t.weight[2] = outer;
        return t;
    }
    t.count = 5;
    const int o[5] = {-(f + 1), -f, 0, f, f + 1};
    const double w[5] = {kSpreadTapOuter * r, kSpreadTapOuter * (1 - r), kSpreadTapCentre, kSpreadTapOuter * (1 - r),
                         kSpreadTapOuter * r};
    for (int i = 0; i < 5; ++i) t.offset[i] = o[i], t.weight[i] = w[i];
    return t;
}

double guardedPow(double x, double e) {
    const double l = e * std::log2(std::max(x, kPowMinBase));
    return std::exp2(std::clamp(l, kPowMinExponent, kPowMaxExponent));
}

} // namespace halo
