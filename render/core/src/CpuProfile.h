#pragma once
// The halo profile function of the CPU reference (mapProfile and mapProfileFiltered in
// shaders/common.glsl), in double precision: used by CpuReference.cpp, defined in
// CpuHaloField.cpp with the rest of the halo field's CPU side.
#include <vector>

#include <glm/glm.hpp>

#include "halo/FramePlan.h"

namespace halo::cpu {

/// The profile of channel c at intensity t.
glm::dvec4 mapProfile(const HaloChannel& c, double t);
/// The profile box-filtered over [t - w/2, t + w/2] (w at least one table entry) through its
/// premultiplied integral `table` (kProfileSize entries, read linearly like the GL texture).
glm::dvec4 mapProfileFiltered(const std::vector<glm::dvec4>& table, const HaloChannel& c, double t, double w);

} // namespace halo::cpu
