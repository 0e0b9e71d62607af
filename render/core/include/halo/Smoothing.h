#pragma once
// Separable Gaussian smoothing of a field on a volume's grid: the smoothed gradients for shading
// and seeding (RenderSettings::gradientSmoothing) and the solid labels' field (solidLabelField).
#include <vector>

#include <glm/glm.hpp>

namespace halo {

/// Below this sigma (voxels) an axis is left as it is.
constexpr double kMinSmoothingSigma = 0.05;

/// The kernel's radius in voxels for `sigma` (voxels): ceil(3 sigma), 0 below kMinSmoothingSigma.
int gaussianRadius(double sigma);

/// The normalised taps exp(-x^2 / (2 sigma^2)) for x = 0 .. gaussianRadius(sigma) (the taps
/// at -x equal those at x; tap 0 once and the others twice sum to 1).
std::vector<double> gaussianTaps(double sigma);

/// Smooths `field` (dims.x * dims.y * dims.z values, i fastest) in place, along each index
/// axis with that axis's sigma in voxels; samples beyond the edges repeat the edge voxel.
template <class T> void gaussianSmooth(std::vector<T>& field, glm::ivec3 dims, glm::dvec3 sigma);

extern template void gaussianSmooth<float>(std::vector<float>&, glm::ivec3, glm::dvec3);
extern template void gaussianSmooth<double>(std::vector<double>&, glm::ivec3, glm::dvec3);

} // namespace halo
