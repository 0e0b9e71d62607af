#pragma once
// Opening what the user brings: scene files, figures carrying a scene in their metadata, halo
// presets, and volumes. Everything is read and validated before the caller's document changes.
#include <functional>
#include <memory>

#include <QString>
#include <QStringList>

#include "halo/LabelMap.h"
#include "halo/Scene.h"
#include "halo/SceneIO.h"
#include "halo/Volume.h"
#include "halo/VolumeIO.h"

namespace studio {

enum class FileKind { Scene, Preset, Figure, Volume };

/// By extension; a .json is a preset when its "format" says so.
FileKind classifyFile(const QString& path);

struct Document {
    halo::Scene scene;
    std::shared_ptr<halo::Volume> volume;
    std::shared_ptr<halo::LabelMap> labels;  ///< the scene's label map, when it names one
    QStringList warnings;  ///< unknown keys, reader notes
};

using Progress = std::function<bool(double)>;

/// The built-in demo scene ("demo", as halo-render draws it) on the phantom of `size`^3.
/// Throws halo::Error.
Document demoDocument(int size);
/// A scene file, or the scene stored in a figure's metadata, and its volume. Throws
/// halo::InputError (the figure has no scene, the file does not validate) or halo::Cancelled.
Document loadSceneDocument(const QString& path, const Progress& progress);
/// A volume file in a new scene that keeps `style`'s halos and render settings; the transfer
/// function and camera come from the volume. Throws halo::InputError or halo::Cancelled.
/// `options` picks a DICOM series or a downsampled load.
Document loadVolumeDocument(const QString& path, const halo::Scene& style, const Progress& progress,
                            const halo::LoadOptions& options = {});

/// What opening a file may have to ask the user. An empty function is a question nobody is
/// there to answer: the first series is opened, a volume too large is an error.
struct OpenQuestions {
    /// A folder (or file) holding several DICOM series: the index of the one to open, or -1 to
    /// cancel.
    std::function<int(const std::vector<halo::DicomSeriesInfo>&)> pickSeries;
    /// The volume of `dims` does not fit this GPU: load it downsampled by `factor`?
    std::function<bool(glm::ivec3 dims, int factor)> acceptDownsample;
};

/// What the GPU takes: whether a volume fits its 3D textures and memory, and the 3D size limit.
struct GpuLimits {
    std::function<bool(const std::shared_ptr<const halo::Volume>&)> fits;
    int maxTextureSize = 2048;
};

/// Runs `load` where the user sees progress and can cancel; false when it failed or was
/// cancelled (the runner has told the user why).
using LoadRunner = std::function<bool(const QString& title, const std::function<Document(const Progress&)>& load,
                                      Document& out)>;

/// Opens a scene, a figure with a scene, or a volume (FileKind of `path`, not a preset), with
/// `style`'s halos for a volume. Asks which series when the DICOM data holds several, and offers
/// a downsampled load when the volume does not fit the GPU. Returns false when the user
/// cancelled or the load failed (reported by `run`), or with `refusal` set when the volume was
/// too large and not downsampled. The caller's document is untouched until it takes `out`.
bool openDocument(const QString& path, FileKind kind, const halo::Scene& style, const OpenQuestions& ask,
                  const GpuLimits& gpu, const LoadRunner& run, Document& out, QString* refusal);

/// Loads a label map for `scene`'s volume (checked against its grid). Throws halo::InputError
/// naming the file, or halo::Cancelled.
std::shared_ptr<halo::LabelMap> loadLabelDocument(const QString& path, const halo::Volume& volume,
                                                  const Progress& progress);
/// The label maps and tables the label dialogs offer.
QString labelFileFilter();

/// The extensions the open dialog offers, as a Qt filter list.
QString openFileFilter();

} // namespace studio
