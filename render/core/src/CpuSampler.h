#pragma once
// The CPU reference's reading of a field between voxels (split from CpuReference.cpp): trilinear
// like GL_LINEAR + GL_CLAMP_TO_EDGE, or Catmull-Rom along one index axis as
// shaders/reconstruction.glsl, in double precision.
#include "halo/Smoothing.h"
#include "halo/Volume.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace halo::cpu {

class Sampler {
public:
    explicit Sampler(const Volume& v) : d_(v.dims()), data_(v.voxelCount()) {
        for (int k = 0; k < d_.z; ++k)
            for (int j = 0; j < d_.y; ++j)
                for (int i = 0; i < d_.x; ++i) data_[idx(i, j, k)] = v.normalizedAt(i, j, k);
    }
    /// Any field in the volume's voxel order (the solid labels' field).
    Sampler(glm::ivec3 dims, const std::vector<float>& f) : d_(dims), data_(f.begin(), f.end()) {}
    /// The volume's normalised values smoothed by a Gaussian of `sigma` voxels per axis (in
    /// double precision, from the file's values rather than the GL renderer's 16-bit copy).
    Sampler(const Volume& v, glm::dvec3 sigma) : Sampler(v) { gaussianSmooth(data_, d_, sigma); }
    Sampler() = default;
    bool empty() const { return data_.empty(); }
    /// Catmull-Rom along index axis `axis` from now on (reconstruction.glsl); -1: trilinear.
    Sampler&& cubicAlong(int axis) && { cubic_ = axis; return std::move(*this); }
    /// With `on`, the uniform cubic B-spline along every axis from now on (reconstruction smooth;
    /// reconstruction.glsl reads the same with 8 trilinear reads).
    Sampler&& smooth(bool on) && { smooth_ = on; return std::move(*this); }
    // Trilinear with clamp-to-edge on texture coordinates, like GL_LINEAR + GL_CLAMP_TO_EDGE; with
    // a cubic axis, Catmull-Rom through the four nearest slices along it (clamped to the edge
    // slices), each bilinear, the result clamped to [0, 1] as the shader's.
    double operator()(glm::dvec3 t) const {
        if (smooth_) return bspline(t);
        if (cubic_ < 0) return linear(t);
        const int a = cubic_;
        const double u = t[a] * d_[a] - 0.5, i0 = std::floor(u), x = u - i0;
        const double x2 = x * x, x3 = x2 * x;
        const double w[4] = {-0.5 * x3 + x2 - 0.5 * x, 1.5 * x3 - 2.5 * x2 + 1.0, -1.5 * x3 + 2.0 * x2 + 0.5 * x, 0.5 * x3 - 0.5 * x2};
        double r = 0;
        for (int c = 0; c < 4; ++c) {
            glm::dvec3 tc = t;
            tc[a] = (std::clamp(i0 - 1.0 + c, 0.0, d_[a] - 1.0) + 0.5) / d_[a];
            r += w[c] * linear(tc);
        }
        return std::clamp(r, 0.0, 1.0);
    }

private:
    // The B-spline's 4 x 4 x 4 taps, indices clamped to the edge voxels (GL_CLAMP_TO_EDGE).
    double bspline(glm::dvec3 t) const {
        int i0[3];
        double w[3][4];
        for (int a = 0; a < 3; ++a) {
            const double u = t[a] * d_[a] - 0.5, f = std::floor(u), x = u - f, s = 1.0 - x;
            i0[a] = int(f) - 1;
            w[a][0] = s * s * s / 6.0;
            w[a][1] = (3.0 * x * x * x - 6.0 * x * x + 4.0) / 6.0;
            w[a][2] = (-3.0 * x * x * x + 3.0 * x * x + 3.0 * x + 1.0) / 6.0;
            w[a][3] = x * x * x / 6.0;
        }
        double r = 0;
        for (int c = 0; c < 4; ++c) {
            const int z = std::clamp(i0[2] + c, 0, d_.z - 1);
            for (int b = 0; b < 4; ++b) {
                const int y = std::clamp(i0[1] + b, 0, d_.y - 1);
                double row = 0;
                for (int a = 0; a < 4; ++a) row += w[0][a] * data_[idx(std::clamp(i0[0] + a, 0, d_.x - 1), y, z)];
                r += w[2][c] * w[1][b] * row;
            }
        }
        return r;
    }
    double linear(glm::dvec3 t) const {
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
    std::size_t idx(int i, int j, int k) const {
        return std::size_t(i) + std::size_t(d_.x) * (std::size_t(j) + std::size_t(d_.y) * k);
    }
    glm::ivec3 d_{0};
    std::vector<double> data_;
    int cubic_ = -1;
    bool smooth_ = false;
};

} // namespace halo::cpu
