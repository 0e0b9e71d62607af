#pragma once
// Which slab program a frame takes (slab.frag and its feature files): every feature define it
// can carry, decided here and nowhere else. slabVariant reads them off the scene and the frame's
// plan; defines() writes them as the program's #defines; slabFeatureSwitches lists each feature
// turned on alone, for the test that compiles every feature (tests/test_shaders.cpp).
#include <functional>
#include <string>
#include <vector>

#include "halo/FramePlan.h"
#include "halo/Halo.h"

namespace halo {
struct Scene;
}

namespace halo::pipeline {

struct SlabVariant {
    bool perspective = false;
    bool gradientTexture = false;  ///< per-voxel gradients from a texture
    int cubicAxis = -1;            ///< Catmull-Rom along this index axis (reconstruction.glsl), -1 none
    bool smooth = false;           ///< the cubic B-spline along every axis (reconstruction.glsl)
    bool shading = false;
    int groups = 1;                ///< groups of four halo channels
    bool halos = false;            ///< seeds at all; the rest of the halo features need it
    bool mergeSeeds = false;       ///< the chunk's seeds merged into S in the pass
    bool tileTermination = false;  ///< tiles below the tile termination opacity marked
    /// Drawn only over tiles whose every pixel is colour-terminated (FramePlan::colorTermination):
    /// the colour's work compiled out, the seeds alone (SEEDS_ONLY, slab_behind.glsl).
    bool seedsOnly = false;
    bool valueTables = false, directionTables = false;  ///< h_v, h_d from tables
    int occlusiveMask = 0, emissiveMask = 0, linkedMask = 0, focusMask = 0, filterMask = 0;
    bool labelDisplay = false, labelSolid = false;
    int labelMask = 0;             ///< channels seeded by their labels' edges
    bool volumeColors = false;
    bool cutFade = false;
    int cutPlanes = 0;             ///< with cutFade: the clip planes the seeds fade towards
    int seedSubsteps = 1;
    bool seedCrossings = false;
    bool prevPoint = false;        ///< with seedCrossings: the previous point kept between chunks
    int surfaceSubsamples = 1;
    /// Bit j: channel j's edge term takes beta's power by squaring (wholeBeta > 0); the power
    /// itself is a uniform, so a drag of beta through whole numbers compiles nothing.
    int wholeBetaMask = 0;
    /// A volume held as several textures (VolumeTextures::brickDefines: VOLUME_BRICKS, BRICK_AXIS
    /// and the bricks' texture units; bricks.glsl); empty for one texture.
    std::vector<std::string> bricks;

    /// The vertex shader: the tile runs with halos, one full-screen triangle without.
    const char* vertexShader() const { return halos ? "tiles.vert" : "fullscreen.vert"; }
    /// The program's #defines (without "#define "). Halo features are left out without halos,
    /// and masks are cut to the frame's groups, so two variants that compile to the same
    /// program have the same defines.
    std::vector<std::string> defines() const;
};

/// The seed's contour exponent where the slab takes its power by squaring (slab_seed.glsl,
/// edgeTerm, uWholeBeta): alpha 1 and a whole beta from 1 to 64; else 0.
int wholeBeta(const HaloChannel& c);

/// The frame's slab program. prevPointUnit: whether the GL has the texture unit the kept
/// previous point needs (kUnitPrevPoint).
SlabVariant slabVariant(const Scene& scene, const FramePlan& plan, bool mergeSeeds, bool tileTermination,
                        bool prevPointUnit);

/// One feature of the slab program switched on, on top of `base`: its name and what it sets.
struct SlabFeatureSwitch {
    std::string name;
    std::function<void(SlabVariant&)> on;
};
/// Every feature of SlabVariant, each turned fully on (every channel of `groups` groups in a
/// mask). A new field of SlabVariant gets a switch here, so the compile test covers it.
std::vector<SlabFeatureSwitch> slabFeatureSwitches(int groups);

} // namespace halo::pipeline
