#include "halo/DemoVolume.h"

#include "halo/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include "Parallel.h"
#include <vector>

namespace halo {

namespace {

// CT-like values on a 0..4000 scale (roughly HU + 1000).
constexpr double kAir = 0, kSoft = 1300, kCsf = 1250, kGrey = 1420, kWhite = 1460, kBone = 3000,
                 kDiploe = 2500, kVessel = 2000, kEye = 1280, kLens = 1600, kMetal = 4000;
constexpr double kNoiseSigma = 18;

std::uint64_t splitmix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

// Standard normal from a voxel index: independent of thread layout, so the phantom is the same
// on every run and machine.
double gaussian(std::uint64_t n) {
    const std::uint64_t a = splitmix(n * 2 + 0x1234), b = splitmix(n * 2 + 1 + 0x1234);
    const double u1 = (double(a >> 11) + 0.5) / 9007199254740992.0;
    const double u2 = double(b >> 11) / 9007199254740992.0;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// Approximate signed distance to an axis-aligned ellipsoid (negative inside), in the units of p.
double ellipsoid(glm::dvec3 p, glm::dvec3 c, glm::dvec3 r) {
    const glm::dvec3 q = (p - c) / r;
    const double l = glm::length(q);
    return (l - 1.0) * std::min({r.x, r.y, r.z});
}

double segment(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b, double radius) {
    const glm::dvec3 ab = b - a;
    const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - (a + t * ab)) - radius;
}

struct Tube { glm::dvec3 a, b; double r; };

} // namespace

Volume makeDemoVolume(int size) {
    if (size < 8 || size > 1024)
        throw InputError("demo volume size must be between 8 and 1024 (got " + std::to_string(size) + ")");
    const double spacing = 192.0 / size;  // the head is ~190 mm wide whatever the resolution
    Volume vol({size, size, size}, VoxelType::UInt16, {spacing, spacing, spacing});
    vol.source = "demo";
    vol.modality = "CT (synthetic phantom)";

    // Geometry in mm, origin at the box centre.
    const double h = 96.0;
    const glm::dvec3 headC(0, 4, 12), headR(70, 84, 80);
    const double skin = 7, skull = 7, diploe = 3.5;
    const std::vector<Tube> vessels = {
        // Internal carotids up the neck, a ring at the base of the brain, arteries up the sides.
        {{-22, 8, -95}, {-20, 6, -45}, 3.0}, {{22, 8, -95}, {20, 6, -45}, 3.0},
        {{-20, 6, -45}, {-16, 0, -20}, 2.6}, {{20, 6, -45}, {16, 0, -20}, 2.6},
        {{-16, 0, -20}, {16, 0, -20}, 2.0}, {{-16, 0, -20}, {-12, 22, -18}, 2.0},
        {{16, 0, -20}, {12, 22, -18}, 2.0}, {{-12, 22, -18}, {12, 22, -18}, 2.0},
        {{-16, 0, -20}, {-45, 10, 10}, 2.2}, {{16, 0, -20}, {45, 10, 10}, 2.2},
        {{-45, 10, 10}, {-35, 20, 55}, 1.8}, {{45, 10, 10}, {35, 20, 55}, 1.8},
        {{0, -30, -15}, {0, -45, 40}, 1.8}, {{0, -45, 40}, {0, -10, 75}, 1.6},
        // Superficial temporal arteries under the skin.
        {{-64, -5, -40}, {-66, 0, 10}, 1.5}, {{64, -5, -40}, {66, 0, 10}, 1.5},
        {{-66, 0, 10}, {-50, 15, 55}, 1.3}, {{66, 0, 10}, {50, 15, 55}, 1.3},
    };
    // Partial volume: the edge a Gaussian point spread makes (erfc of the signed distance), its
    // 10-90% width about two voxels, as a clinical CT's at 1 mm. A linear ramp of that width
    // kinks where it meets 0 and 1; the gradients that shade a surface then change with where
    // the surface falls between voxel planes, and a sphere facing the viewer shows rings.
    const double psf = 0.8 * spacing;

    auto cover = [psf](double sd) { return 0.5 * std::erfc(sd / (psf * std::numbers::sqrt2)); };

    auto valueAt = [&](glm::dvec3 p) {
        double v = kAir;
        auto layer = [&](double sd, double value) { v += (value - v) * cover(sd); };
        // Neck, then head skin; the face: nose and eye bulges under the skin.
        const double neckR = 48 + 0.0 * p.z;
        const double neck = std::max(glm::length(glm::dvec2(p.x / 1.0, (p.y - 10) / 1.1)) - neckR,
                                     std::max(p.z - 10, -h - 10 - p.z));
        const double nose = std::max(ellipsoid(p, {0, -86, 0}, {11, 16, 24}), p.y + 72 - 0.0);
        double outer = std::min({ellipsoid(p, headC, headR), neck, ellipsoid(p, {0, -84, 5}, {12, 10, 22}), nose});
        layer(outer, kSoft);
        // Skull: outer table, diploe, inner table; eye sockets cut through the front.
        const double skullOuter = ellipsoid(p, headC, headR - skin);
        const double skullInner = ellipsoid(p, headC, headR - skin - skull);
        const double sockets = std::min(ellipsoid(p, {-30, -70, 22}, {17, 22, 14}),
                                        ellipsoid(p, {30, -70, 22}, {17, 22, 14}));
        const double foramen = ellipsoid(p, {0, 18, -64}, {18, 24, 22});
        const double boneShell = std::max({skullOuter, -skullInner, -sockets, -foramen});
        layer(boneShell, kBone);
        const double mid = ellipsoid(p, headC, headR - skin - 0.5 * skull);
        layer(std::max(std::fabs(mid) - diploe * 0.5, std::max(-sockets, -foramen)), kDiploe);
        // Brain: grey matter, white matter core, ventricles.
        const double brain = ellipsoid(p, headC, headR - skin - skull - 3.0);
        layer(brain, kGrey);
        layer(ellipsoid(p, headC + glm::dvec3(0, 0, 4), (headR - skin - skull) * 0.68), kWhite);
        const double ventricles = std::min(ellipsoid(p, {-9, 10, 24}, {6, 26, 11}),
                                           ellipsoid(p, {9, 10, 24}, {6, 26, 11}));
        layer(ventricles, kCsf);
        // Eyes with lenses.
        for (double sx : {-30.0, 30.0}) {
            layer(ellipsoid(p, {sx, -72, 22}, {12, 12, 12}), kEye);
            layer(ellipsoid(p, {sx, -83, 22}, {5, 2.5, 5}), kLens);
        }
        // Vessels.
        double vs = 1e9;
        for (const auto& t : vessels) vs = std::min(vs, segment(p, t.a, t.b, t.r));
        layer(vs, kVessel);
        // A metal fiducial bead outside the head, as taped on for navigation scans.
        const double bead = std::max(2.5, 1.5 * spacing);
        layer(ellipsoid(p, {-78, -70, 70}, {bead, bead, bead}), kMetal);
        return v;
    };

    std::uint16_t* out = reinterpret_cast<std::uint16_t*>(vol.data());
    auto work = [&](std::size_t z0, std::size_t z1) {
        for (int k = int(z0); k < int(z1); ++k)
            for (int j = 0; j < size; ++j)
                for (int i = 0; i < size; ++i) {
                    const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) * spacing - h;
                    const std::size_t n = std::size_t(i) + std::size_t(size) * (j + std::size_t(size) * k);
                    double v = valueAt(p) + kNoiseSigma * gaussian(n);
                    out[n] = static_cast<std::uint16_t>(std::clamp(std::lround(v), 0L, 4000L));
                }
    };
    parallelRanges(std::size_t(size), std::min(workerCount(), 8), work);
    vol.updateStatistics();
    return vol;
}

} // namespace halo
