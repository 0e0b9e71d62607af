#pragma once
// The programs a scene can reach in one discrete edit, compiled before its first frame, so that
// a drag or a switch compiles nothing while the user waits (a slab program takes hundreds of
// milliseconds to compile on llvmpipe: bench/README.md, "Edit latency").
#include <functional>
#include <string>
#include <vector>

#include "halo/Renderer.h"

namespace halo {

struct Scene;

/// The scenes one edit away from `scene` whose programs differ from its own: for each drawn halo
/// its type switched (emissive / occlusive: the slab's and the update's channel masks), and, where
/// α is 1, β moved off or onto a whole number from 1 to 64 (the slab takes such a power by
/// squaring, a define: SlabVariant::wholeBetaMask). Continuous parameters that are uniforms
/// (β's value, the spread, opacities, colours) need none.
std::vector<Scene> oneEditAway(const Scene& scene);

/// Compiles the programs of a width x height frame of `scene` and of oneEditAway(scene) by
/// rendering each once, smaller by a power of two with the halo widths set at a size as much
/// smaller (the same defines and the same compiled code on llvmpipe, WarmPrograms.cpp).
/// Returns the programs compiled so far (FrameStats::programs). The renderer's last image is
/// one of these frames afterwards. `stop`, when given, is asked before each frame: true ends
/// the warm-up there (the studio's render thread, when a frame is asked for). `features`, when
/// given, receives each warm frame's FrameStats::features (what the studio keys its warm-ups on).
int warmPrograms(Renderer& renderer, const Scene& scene, int width, int height,
                 const std::function<bool()>& stop = {}, std::vector<std::vector<std::string>>* features = nullptr);

} // namespace halo
