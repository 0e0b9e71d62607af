#pragma once
// Where the viewing ray through a pixel first meets a visible structure (focus-point picking).
#include <optional>

#include <glm/glm.hpp>

namespace halo {

class Volume;
struct Scene;

/// Casts the ray through pixel (x, y) of a width x height view (y = 0 the bottom row, pixel
/// centres at +0.5) against the scene's transfer function, compositing opacity front to back
/// with the renderer's sampling, and returns the world position (mm) where the accumulated
/// opacity first reaches `opacityThreshold`; nothing when the ray misses or stays transparent.
std::optional<glm::dvec3> pickFirstHit(const Volume& volume, const Scene& scene, double x, double y,
                                       int width, int height, double opacityThreshold = 0.5);

/// Where a template's focus starts: the first visible structure along the ray through the view's
/// centre (scene.width x scene.height) or, when that ray misses, the hit nearest the centre on
/// rings around it (up to a third of the view out). Nothing when the view shows no structure.
std::optional<glm::dvec3> pickNearViewCentre(const Volume& volume, const Scene& scene);

/// Moves the focus point of every halo with an enabled focus region to pickNearViewCentre, so a
/// focus template glows on what the view shows rather than around a point inside the volume.
/// Returns whether it found a structure (false: the points stay as they are).
bool placeFocusAtViewCentre(Scene& scene, const Volume& volume);

/// Projects a world point into the view: pixel coordinates (bottom-up) and eye depth.
glm::dvec3 projectToView(const Scene& scene, const Volume& volume, glm::dvec3 world, int width, int height);

} // namespace halo
