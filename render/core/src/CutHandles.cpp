#include "halo/CutHandles.h"

#include "halo/Picking.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

#include <algorithm>
#include <cmath>

namespace halo {

namespace {

constexpr double kMinCropGap = 0.01;  // a crop face keeps this fraction of the box from its opposite

struct BoxFrame {
    glm::dmat3 axes;
    glm::dvec3 extent;
    glm::dvec3 world(const glm::dvec3& t) const { return axes * ((t - 0.5) * extent); }
};

BoxFrame boxFrame(const Scene& s, const Volume& v) { return {sceneAxes(s, v), v.extent()}; }

glm::dvec2 screenOf(const Scene& s, const Volume& v, const glm::dvec3& w, int width, int height) {
    return glm::dvec2(projectToView(s, v, w, width, height));
}

// Screen pixels per mm along `dir` from `at`; "up" at the local scale when dir faces the viewer.
glm::dvec2 pxPerMm(const Scene& s, const Volume& v, const glm::dvec3& at, const glm::dvec3& dir, int width,
                   int height) {
    const double len = 0.05 * glm::length(v.extent());
    const glm::dvec2 a = screenOf(s, v, at, width, height), b = screenOf(s, v, at + dir * len, width, height);
    glm::dvec2 d = (b - a) / len;
    // The local scale: pixels per mm across the view at that depth (the camera's x in world).
    const glm::dmat3 toWorld = glm::mat3_cast(s.camera.rotation);
    const glm::dvec2 c = screenOf(s, v, at + toWorld[0] * len, width, height);
    const double scale = glm::length(c - a) / len;
    if (glm::length(d) < 0.25 * scale) d = glm::dvec2(0, scale);
    return d;
}

} // namespace

std::vector<CutHandle> cutHandles(const Scene& scene, const Volume& volume, int width, int height) {
    std::vector<CutHandle> out;
    const BoxFrame box = boxFrame(scene, volume);
    const glm::dvec3 lo = scene.clipping.cropLo, hi = scene.clipping.cropHi, mid = 0.5 * (lo + hi);
    for (int a = 0; a < 3; ++a)
        for (int up = 0; up < 2; ++up) {
            glm::dvec3 t = mid;
            t[a] = up ? hi[a] : lo[a];
            const glm::dvec3 p = box.world(t);
            const glm::dvec3 n = box.axes[a] * (up ? 1.0 : -1.0);
            CutHandle h;
            h.kind = CutHandle::Kind::CropFace;
            h.index = a * 2 + up;
            h.screen = screenOf(scene, volume, p, width, height);
            h.pxPerMm = pxPerMm(scene, volume, p, n, width, height);
            out.push_back(h);
        }
    const glm::dvec3 centre = box.world(mid);
    for (std::size_t i = 0; i < scene.clipping.planes.size(); ++i) {
        const ClipPlane& pl = scene.clipping.planes[i];
        if (!pl.enabled || !(glm::length(pl.normal) > 1e-12)) continue;
        const glm::dvec3 n = glm::normalize(pl.normal);
        const glm::dvec3 p = centre - n * glm::dot(n, centre - pl.point);  // the plane's point nearest the box's centre
        CutHandle h;
        h.kind = CutHandle::Kind::Plane;
        h.index = int(i);
        h.screen = screenOf(scene, volume, p, width, height);
        h.pxPerMm = pxPerMm(scene, volume, p, n, width, height);
        out.push_back(h);
    }
    return out;
}

std::vector<std::pair<glm::dvec2, glm::dvec2>> cropBoxEdges(const Scene& scene, const Volume& volume, int width,
                                                            int height) {
    const BoxFrame box = boxFrame(scene, volume);
    const glm::dvec3 lo = scene.clipping.cropLo, hi = scene.clipping.cropHi;
    auto corner = [&](int c) {
        const glm::dvec3 t(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
        return screenOf(scene, volume, box.world(t), width, height);
    };
    std::vector<std::pair<glm::dvec2, glm::dvec2>> edges;
    for (int c = 0; c < 8; ++c)
        for (int bit : {1, 2, 4})
            if (!(c & bit)) edges.emplace_back(corner(c), corner(c | bit));
    return edges;
}

int nearestCutHandle(const std::vector<CutHandle>& handles, glm::dvec2 at, double radius) {
    int best = -1;
    double bestD = radius;
    for (std::size_t i = 0; i < handles.size(); ++i) {
        const double d = glm::length(handles[i].screen - at);
        if (d <= bestD) {
            bestD = d;
            best = int(i);
        }
    }
    return best;
}

void dragCutHandle(Scene& scene, const Volume& volume, const CutHandle& h, glm::dvec2 dragPx) {
    const double l2 = glm::dot(h.pxPerMm, h.pxPerMm);
    if (!(l2 > 0)) return;
    const double mm = glm::dot(dragPx, h.pxPerMm) / l2;
    if (h.kind == CutHandle::Kind::Plane) {
        if (h.index < 0 || h.index >= int(scene.clipping.planes.size())) return;
        ClipPlane& pl = scene.clipping.planes[std::size_t(h.index)];
        pl.point += glm::normalize(pl.normal) * mm;
        return;
    }
    const int a = h.index / 2;
    const bool up = h.index % 2;
    const double f = mm / volume.extent()[a];
    glm::dvec3& lo = scene.clipping.cropLo;
    glm::dvec3& hi = scene.clipping.cropHi;
    if (up) hi[a] = std::clamp(hi[a] + f, lo[a] + kMinCropGap, 1.0);
    else lo[a] = std::clamp(lo[a] - f, 0.0, hi[a] - kMinCropGap);
}

} // namespace halo
