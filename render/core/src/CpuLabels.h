#pragma once
// The CPU reference's label lookups (CpuReference.cpp; slab_labels.glsl's labelsAt is the GL side).
#include "halo/FramePlan.h"
#include "halo/LabelMap.h"

#include <array>

#include <glm/glm.hpp>

namespace halo::cpu {

// The label tables at a point: the entries of the labels of the 8 voxels around it (nearest
// lookups, clamped at the edges) blended with the trilinear weights, so a label's boundary is a
// smooth ramp of its weights (FramePlan.h, LabelRow). grad: the gradient of the blended h_l of
// every channel along the index axes i, j, k (per voxel).
struct LabelSample {
    LabelSample() { halo.fill(1.0); }
    HaloValues halo;
    glm::dvec4 color{0};
    double show = 1, solid = 0;
    std::array<HaloValues, 3> grad{};
};
class LabelSampler {
public:
    LabelSampler(const LabelMap* map, const FramePlan& plan) : map_(plan.usesLabels() ? map : nullptr), plan_(plan) {}
    bool active() const { return map_ != nullptr; }
    LabelSample operator()(glm::dvec3 t) const {
        LabelSample s;
        if (!map_) return s;
        const glm::ivec3 d = map_->dims;
        const glm::dvec3 u = t * glm::dvec3(d) - 0.5;
        const glm::dvec3 f = glm::floor(u);
        const glm::dvec3 w = u - f;
        const glm::ivec3 i0(f);
        s.halo.fill(0.0);
        s.show = 0;
        const std::size_t n = std::size_t(plan_.labelCount);
        for (int c = 0; c < 8; ++c) {
            const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
            const std::size_t l = std::size_t(map_->at(i0.x + dx, i0.y + dy, i0.z + dz));
            const glm::dvec3 t(dx ? w.x : 1 - w.x, dy ? w.y : 1 - w.y, dz ? w.z : 1 - w.z);
            const double wt = t.x * t.y * t.z;
            for (int j = 0; j < plan_.groups * kHaloGroupSize; ++j) {
                const double h = plan_.labelTable[(kLabelRowHalo + j / kHaloGroupSize) * n + l][j % kHaloGroupSize];
                s.grad[0][j] += (dx ? 1.0 : -1.0) * t.y * t.z * h;
                s.grad[1][j] += (dy ? 1.0 : -1.0) * t.x * t.z * h;
                s.grad[2][j] += (dz ? 1.0 : -1.0) * t.x * t.y * h;
                s.halo[j] += wt * h;
            }
            s.color += wt * plan_.labelTable[kLabelRowColor * n + l];
            s.show += wt * plan_.labelTable[kLabelRowShow * n + l].r;
            s.solid += wt * plan_.labelTable[kLabelRowShow * n + l].g;
        }
        return s;
    }

private:
    const LabelMap* map_;
    const FramePlan& plan_;
};

// The transfer function's colour at a point with its labels applied: recoloured, hidden, faded or
// made solid.
inline glm::dvec4 labelled(glm::dvec4 c, const LabelSample& l) {
    return glm::dvec4(glm::dvec3(c) * (1.0 - l.color.a) + glm::dvec3(l.color), std::max(c.a * l.show, l.solid));
}

} // namespace halo::cpu
