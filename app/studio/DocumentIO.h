#pragma once
// Opening what the user brings: scene files, figures carrying a scene in their metadata, halo
// presets, and volumes. Everything is read and validated before the caller's document changes.
#include <functional>
#include <memory>

#include <QString>
#include <QStringList>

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

/// The extensions the open dialog offers, as a Qt filter list.
QString openFileFilter();

} // namespace studio
