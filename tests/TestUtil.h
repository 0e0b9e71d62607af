#pragma once
// Helpers shared by the tests: one headless GL context per process, small synthetic volumes,
// and image comparison that writes the images and a diff on failure.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "halo/Context.h"
#include "halo/CpuReference.h"
#include "halo/DemoVolume.h"
#include "halo/Image.h"
#include "halo/LabelMap.h"
#include "halo/Renderer.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

namespace halo::test {

/// The process's OSMesa context and a renderer on it (made on first use).
Renderer& renderer();

/// One GL frame of `s` on `v` with options `o`: the image, the halo buffers and the stats.
struct Frame {
    Image image;
    HaloBuffers buffers;
    FrameStats stats;
};
Frame renderFrame(const std::shared_ptr<Volume>& v, const Scene& s, const RenderOptions& o);
/// The largest element-wise |a - b| (1e30 when the sizes differ).
double largestDifference(const std::vector<float>& a, const std::vector<float>& b);

/// Noisy uint8 volume with two overlapping spheres of different values.
Volume makeSpheres(glm::ivec3 dims, glm::dvec3 spacing = {1, 1, 1});
/// Float32 volume with a smooth torus-like blob and a plane, optional NaN/inf voxels.
Volume makeBlobFloat(glm::ivec3 dims, glm::dvec3 spacing = {1, 1, 1}, bool nonFinite = false);

/// A scene on the volume with the default transfer function and a standard view; its halo
/// widths are defined at its own size (haloSettings.referenceSize = min(w, h)).
Scene sceneFor(const Volume& v, int w, int h);

/// A built-in template applied as if designed at the scene's size (the template's N passes at
/// min(width, height), not at the template's 512): small test renders keep all their passes.
void applyTemplate(Scene& s, const std::string& name);

struct Comparison {
    ImageDifference diff;
    std::string where;  ///< folder where images were written (on failure)
};
/// Renders on GL and CPU and compares; writes gl.png, cpu.png and diff.png under
/// HALO_TEST_OUTPUT/<name> when the thresholds fail. `supersample`: both render at that many
/// times the size and box-downsample (RenderOptions::supersample, CpuRenderOptions::supersample).
Comparison compareGlCpu(const std::shared_ptr<Volume>& v, const Scene& s, const std::string& name,
                        double maxRmse, double maxAbs, int supersample = 1);

std::string outputDir(const std::string& name);
bool sharedDataAvailable();
std::string sharedData(const std::string& rel);
/// A scan of ../shared/data (path relative to it) loaded at 1/downsample of its resolution (2:
/// the tests' size), or null where the folder lacks it.
std::shared_ptr<Volume> sharedScan(const std::string& rel, int downsample = 2);

/// Labels on v's grid: 3 ("Ball") in a ball left of centre, 9 ("Top") in the top third outside
/// it, 0 elsewhere (the label map's dense indices 1, 2 and 0).
std::shared_ptr<LabelMap> ballAndTopLabels(const Volume& v);

} // namespace halo::test
