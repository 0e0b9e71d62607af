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

/// `scene` with each built-in template applied (applyPreset, as the studio's Templates menu
/// does; a template's focus point, which the studio moves to the view's centre, is a uniform),
/// in builtinPresetNames() order: a template's halo types, group count, focus, labels, depth
/// fade and shading are defines.
std::vector<Scene> templateScenes(const Scene& scene);

struct WarmOptions {
    /// Also the programs of templateScenes(scene), after those one edit away.
    bool templates = true;
    /// Asked before each warm frame and between its chunks: true ends the warm-up there (the
    /// studio's render thread, when a frame, an export or a task is asked for).
    std::function<bool()> stop;
    /// Receives each warm frame's FrameStats::features (what the studio keys its warm-ups on).
    std::vector<std::vector<std::string>>* features = nullptr;
};

/// Compiles the programs of a width x height frame of `scene`, of oneEditAway(scene) and (with
/// options.templates) of templateScenes(scene) by rendering each once, smaller by a power of two
/// with the halo widths set at a size as much smaller (the same defines and the same compiled
/// code on llvmpipe, WarmPrograms.cpp). Returns the programs compiled so far
/// (FrameStats::programs, as of the last warm frame finished). options.stop is asked before each
/// frame and between its chunks, so a frame asked for waits at most about one program's compile.
/// The renderer's last image is one of these frames afterwards. Every
/// program warmed fits the program cache with the frame's own (ShaderLibrary::kCacheBound; the
/// test WarmPrograms.* counts them).
int warmPrograms(Renderer& renderer, const Scene& scene, int width, int height, const WarmOptions& options = {});

} // namespace halo
