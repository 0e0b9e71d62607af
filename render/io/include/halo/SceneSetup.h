#pragma once
// Turning a scene file's volume source into a loaded volume, and filling what the scene left to
// the volume (camera framing, default transfer function). Shared by halo-render and halo-studio.
#include <functional>
#include <memory>
#include <string>

#include "halo/LabelMap.h"
#include "halo/SceneIO.h"
#include "halo/Volume.h"
#include "halo/VolumeIO.h"

namespace halo {

/// Loads the volume a scene names (the demo, or a file through VolumeIO). Throws InputError.
/// `options` chooses a DICOM series or a downsampled load (a factor above 1 there replaces the
/// scene's volume.downsample); its progress is replaced by `progress`.
std::shared_ptr<Volume> loadSceneVolume(const VolumeSource& src,
                                        const std::function<bool(double)>& progress = {},
                                        std::string* notes = nullptr, const LoadOptions& options = {});
/// Loads the label map a scene names (LabelSettings::path, with its tables) and checks that it lies
/// on the scan's grid (a DICOM SEG is placed on it); null when the scene names none. Throws
/// InputError naming the file.
std::shared_ptr<LabelMap> loadSceneLabels(const LabelSettings& labels, const Volume& scan,
                                          const std::function<bool(double)>& progress = {},
                                          std::string* notes = nullptr);
/// Fills the parts the scene file did not give from the volume: transfer function, camera
/// orientation (standard view) and framing.
void completeScene(Scene& s, const ReadReport& given, const Volume& v);

/// The part of the volume's box (index-aligned mm, box centred at the origin) that holds the
/// voxels the transfer function makes visible, grown by one voxel; the whole box when no voxel
/// is visible.
struct ContentBox {
    glm::dvec3 lo{0}, hi{0};
};
ContentBox visibleContent(const Volume& v, const ColorRamp& transferFunction);
/// Frames the scene's visible content (its bounding sphere, see Camera::fitBox, in the scene's
/// orientation) from the camera's current direction.
void frameVisibleContent(Scene& s, const Volume& v);

/// The frame the studio renders while the user drags: 1/`divisor` of the view's size (at least
/// 16 pixels a side), a sample distance of at least kPreviewSampleDistance voxels, one seed
/// sample a slice (RenderSettings::seedSubsteps 1), and, unless the
/// scene has a reference size (the renderer then scales the halos itself), log2(divisor) fewer
/// spreading passes so halos keep their width when the preview is scaled up. `halo-bench
/// table1` times exactly this frame.
constexpr double kPreviewSampleDistance = 2.0;
struct PreviewFrame {
    Scene scene;
    int width = 0, height = 0;
};
PreviewFrame previewFrame(const Scene& scene, int viewWidth, int viewHeight, int divisor);

} // namespace halo
