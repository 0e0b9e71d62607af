#pragma once
// The independent CPU implementation, in double precision, of the whole frame: slicing,
// classification, shading, compositing and the halo pipeline. It is the oracle the tests hold
// the GL renderer against; it follows the conventions in FrameSetup.h and the steps of
// the paper (docs/halo-pipeline.md), with the decisions documented there and in CpuReference.cpp.
#include <array>
#include <functional>
#include <vector>

#include "halo/FrameSetup.h"
#include "halo/Image.h"

namespace halo {

class Volume;
class LabelMap;
struct Scene;

/// Every buffer of the frame, for tests that must check them all (NaN, range).
struct CpuFrameBuffers {
    /// Halo channels group by group (the layers of the GL images), each 4 doubles a pixel,
    /// bottom-up rows.
    std::vector<double> lastSeed;     ///< S (cumulative seeds) after the last chunk
    std::vector<double> lastField;    ///< H of the last generation
    std::vector<double> accumulated;  ///< running max of H (emissive and occlusive channels)
    int generations = 0;
    int groups = 1;  ///< groups of four channels in the buffers (FramePlan::groups)
};

struct CpuRenderOptions {
    int threads = 0;                          ///< 0: hardware concurrency
    std::function<bool(double)> progress;     ///< return false to cancel (throws Cancelled)
    FrameWindow window;                       ///< render one tile of a larger image (FrameSetup.h)
    const LabelMap* labels = nullptr;         ///< the scene's label map, on the volume's grid
    /// Stop shading and compositing a ray's samples at FramePlan::colorTermination (with halos
    /// they still seed); off, for the test of its bound, every sample is composited.
    bool colorTermination = true;
    /// Render at supersample x the size on each axis and box-downsample (RenderOptions::
    /// supersample, exportSupersample in Scene.h); the buffers stay at the larger size. 1 to 4;
    /// not with a window.
    int supersample = 1;
};

/// Renders the scene's volume, premultiplied RGBA; the background is composited unless the
/// scene asks for a transparent one. Throws RenderError for a degenerate setup.
Image renderCpuReference(const Volume& volume, const Scene& scene, int width, int height,
                         const CpuRenderOptions& options = {}, CpuFrameBuffers* buffers = nullptr);

/// Halo generation (Section 3.2) on one channel of a w x h seed image (bottom-up rows):
/// H0 = |grad S| scaled so a hard edge gives 1, then N spreading passes with steps
/// stepScale x 2^(N-i), read linearly between pixels (spreadTaps in FrameSetup.h).
std::vector<double> generateHaloFieldCpu(const std::vector<double>& seed, int w, int h,
                                         int passes, double spread, double stepScale = 1.0);

/// a + t max(0, b - a), element by element: the depth window's mix of a field that is due with
/// the next one, a fraction t due (FramePlan::lagBlend). Only the next field's increase is mixed
/// in: the field that is due counts in full, so the running max keeps every field whole.
std::vector<double> mixFields(const std::vector<double>& a, const std::vector<double>& b, double t);

/// A plain low-pass of the seeds with the same N passes (Figure 3 (b)): what the paper shows
/// loses small structures. For the tests.
std::vector<double> lowPassSeedsCpu(const std::vector<double>& seed, int w, int h, int passes,
                                    double spread);

} // namespace halo
