#pragma once
// The time of a frame by stage: what Renderer::render reports (FrameStats::stages) and what each
// pass adds to as it ends (pipeline/PassContext.h), so the passes need not know the renderer.

namespace halo {

/// Where a frame's time went, by stage (ms), measured when RenderOptions::timeStages is set: the
/// renderer then waits for the GPU after every stage (glFinish), so the frame is slower, but the
/// shares are those of the work itself (halo-bench prints them).
struct StageTimes {
    double setup = 0;       ///< tables, slice ranges, targets, programs
    double slab = 0;        ///< slab passes (sampling, shading, seeding)
    double merge = 0;       ///< folding a chunk's seeds into S
    double generation = 0;  ///< gradient and spreading passes, the tile list
    double update = 0;      ///< running max and emissive composite
    double depthWindow = 0; ///< copies into the depth window's ring
    double final = 0;       ///< over the background
    double total() const { return setup + slab + merge + generation + update + depthWindow + final; }
};

} // namespace halo
