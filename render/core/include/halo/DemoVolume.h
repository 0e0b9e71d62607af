#pragma once
#include "halo/Volume.h"

namespace halo {

/// The built-in demo: a deterministic head-like CT phantom of size^3 uint16 voxels (1 mm
/// spacing at size 192, scaled otherwise): skin and soft tissue, a skull with diploe, brain with
/// ventricles, eyes, a nose, contrast-filled vessels, a metal fiducial bead that fixes the value
/// range to 0..4000, partial-volume edges and Gaussian noise. Axes are LPS (x patient left,
/// y posterior, z superior). Throws InputError if size < 8 or > 1024.
Volume makeDemoVolume(int size = 192);

} // namespace halo
