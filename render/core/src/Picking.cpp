#include "halo/Picking.h"

#include "halo/FrameSetup.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

#include <algorithm>
#include <cmath>

namespace halo {

namespace {
double trilinear(const Volume& v, glm::dvec3 t) {
    const glm::ivec3 d = v.dims();
    const glm::dvec3 u = t * glm::dvec3(d) - 0.5;
    const glm::dvec3 f = glm::floor(u), w = u - f;
    const glm::ivec3 i0(f);
    double r = 0;
    for (int c = 0; c < 8; ++c) {
        const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
        const double wt = (dx ? w.x : 1 - w.x) * (dy ? w.y : 1 - w.y) * (dz ? w.z : 1 - w.z);
        if (wt == 0) continue;
        r += wt * v.normalizedAt(std::clamp(i0.x + dx, 0, d.x - 1), std::clamp(i0.y + dy, 0, d.y - 1),
                                 std::clamp(i0.z + dz, 0, d.z - 1));
    }
    return r;
}
} // namespace

std::optional<glm::dvec3> pickFirstHit(const Volume& volume, const Scene& scene, double x, double y,
                                       int width, int height, double opacityThreshold) {
    if (width < 1 || height < 1 || x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
    const FrameSetup fs = makeFrameSetup(scene, volume, width, height);
    glm::dvec3 o, d;
    fs.rayAt(x, y, o, d);  // the ray through the exact (sub-pixel) position
    int k0 = 0, k1 = -1;
    if (!fs.sliceRange(o, d, k0, k1)) return std::nullopt;
    const glm::dvec3 ot = glm::dvec3(fs.eyeToTex * glm::dvec4(o, 1)), dt = glm::dmat3(fs.eyeToTex) * d;
    const glm::dmat4 eyeToWorld = glm::inverse(fs.view);
    const double c = -d.z, d0 = -o.z, expo = (fs.step / c) / fs.unitLength;
    double a = 0;
    for (int k = k0; k <= k1; ++k) {
        const double t = (fs.dmin + (k + 0.5) * fs.step - d0) / c;
        const double f = trilinear(volume, ot + t * dt);
        const double al = 1.0 - std::pow(1.0 - std::clamp(scene.transferFunction.evaluate(f).a, 0.0, 1.0), expo);
        a += (1.0 - a) * al;
        if (a >= opacityThreshold) return glm::dvec3(eyeToWorld * glm::dvec4(o + t * d, 1.0));
    }
    return std::nullopt;
}

glm::dvec3 projectToView(const Scene& scene, const Volume& volume, glm::dvec3 world, int width, int height) {
    const FrameSetup fs = makeFrameSetup(scene, volume, width, height);
    const glm::dvec3 e = glm::dvec3(fs.view * glm::dvec4(world, 1.0));
    const double depth = -e.z;
    double nx, ny;
    if (fs.perspective) {
        nx = e.x / (depth * fs.tanHalfFovY * fs.aspect);
        ny = e.y / (depth * fs.tanHalfFovY);
    } else {
        nx = e.x / (fs.orthoHalfHeight * fs.aspect);
        ny = e.y / fs.orthoHalfHeight;
    }
    return {(nx + 1.0) * 0.5 * width, (ny + 1.0) * 0.5 * height, depth};
}

std::optional<glm::dvec3> pickNearViewCentre(const Volume& volume, const Scene& scene) {
    const int w = std::max(scene.width, 1), h = std::max(scene.height, 1);
    const double cx = w * 0.5, cy = h * 0.5;
    if (auto hit = pickFirstHit(volume, scene, cx, cy, w, h)) return hit;
    // The centre may fall between structures (the tooth's roots, a gap in a cut): the nearest
    // ring that meets one, 16 rays a ring, so the focus still starts near what the user looks at.
    const double step = std::min(w, h) / 40.0;
    for (int ring = 1; ring <= 13; ++ring)
        for (int a = 0; a < 16; ++a) {
            const double t = a * (2.0 * 3.14159265358979323846 / 16.0);
            const double x = cx + ring * step * std::cos(t), y = cy + ring * step * std::sin(t);
            if (auto hit = pickFirstHit(volume, scene, x, y, w, h)) return hit;
        }
    return std::nullopt;
}

bool placeFocusAtViewCentre(Scene& scene, const Volume& volume) {
    bool any = false;
    for (const HaloParams& hp : scene.halos) any |= hp.focus.enabled;
    if (!any) return false;
    const std::optional<glm::dvec3> hit = pickNearViewCentre(volume, scene);
    if (!hit) return false;
    for (HaloParams& hp : scene.halos)
        if (hp.focus.enabled) hp.focus.point = *hit;
    return true;
}

} // namespace halo
