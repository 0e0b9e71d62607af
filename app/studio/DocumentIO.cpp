#include "DocumentIO.h"

#include <QFileInfo>
#include <QObject>

#include <algorithm>

#include "halo/SceneSetup.h"
#include "halo/Error.h"
#include "halo/Image.h"

namespace studio {

FileKind classifyFile(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == "json") return halo::isPresetFile(path.toStdString()) ? FileKind::Preset : FileKind::Scene;
    if (halo::isSupportedImageExtension(path.toStdString()) && QFileInfo(path).isFile()) {
        if (suffix != "tif" && suffix != "tiff") return FileKind::Figure;
        // A TIFF is a figure when it carries a scene, else a slice of a stack.
        try {
            std::string json;
            halo::readImage(path.toStdString(), &json);
            if (!json.empty()) return FileKind::Figure;
        } catch (const halo::Error&) {
        }
    }
    return FileKind::Volume;
}

Document demoDocument(int size) {
    // The same demo figure halo-render draws by default.
    Document d;
    halo::ReadReport report;
    d.scene = halo::builtinScene("demo", &report);
    d.scene.volume = halo::VolumeSource{};
    d.scene.volume.demoSize = size;
    d.volume = halo::loadSceneVolume(d.scene.volume);
    halo::completeScene(d.scene, report, *d.volume);
    return d;
}

Document loadSceneDocument(const QString& path, const Progress& progress) {
    const std::string p = path.toStdString();
    Document d;
    halo::ReadReport report;
    if (classifyFile(path) == FileKind::Figure) {
        std::string json;
        halo::readImage(p, &json);
        if (json.empty())
            throw halo::InputError(p + ": this image carries no Halo Studio scene (only figures exported "
                                       "by Halo Studio or halo-render can be reopened)");
        d.scene = halo::sceneFromJson(json, p, QFileInfo(path).absolutePath().toStdString(), &report);
    } else {
        d.scene = halo::readSceneFile(p, &report);
    }
    for (const auto& w : report.warnings) d.warnings << QString::fromStdString(w);
    std::string notes;
    d.volume = halo::loadSceneVolume(d.scene.volume, progress, &notes);
    if (!notes.empty()) d.warnings << QString::fromStdString(notes).trimmed();
    notes.clear();
    d.labels = halo::loadSceneLabels(d.scene.labels, *d.volume, progress, &notes);
    for (const auto& w : halo::labelWarnings(d.scene, d.labels.get())) d.warnings << QString::fromStdString(w);
    halo::completeScene(d.scene, report, *d.volume);
    return d;
}

std::shared_ptr<halo::LabelMap> loadLabelDocument(const QString& path, const halo::Volume& volume,
                                                  const Progress& progress) {
    halo::LabelSettings ls;
    ls.path = QFileInfo(path).absoluteFilePath().toStdString();
    return halo::loadSceneLabels(ls, volume, progress);
}

QString labelFileFilter() {
    return QObject::tr("Label maps (*.nii *.nii.gz *.nrrd *.nhdr *.seg.nrrd *.mha *.mhd *.dcm);;All files (*)");
}

Document loadVolumeDocument(const QString& path, const halo::Scene& style, const Progress& progress,
                            const halo::LoadOptions& options) {
    Document d;
    d.scene = style;
    d.scene.volume = halo::VolumeSource{};
    d.scene.volume.builtin.clear();
    d.scene.volume.path = QFileInfo(path).absoluteFilePath().toStdString();
    d.scene.volume.series = options.dicomSeries;  // the series picked, kept in the scene by UID
    d.scene.volume.downsample = std::max(1, options.downsample);  // the downsampled load accepted, likewise
    d.scene.camera = halo::Camera{};
    d.scene.camera.projection = style.camera.projection;
    d.scene.labels.path.clear();  // another scan: the old label map does not lie on its grid
    d.scene.labels.tables.clear();
    std::string notes;
    d.volume = halo::loadSceneVolume(d.scene.volume, progress, &notes, options);
    if (!notes.empty()) d.warnings << QString::fromStdString(notes).trimmed();
    halo::completeScene(d.scene, halo::ReadReport{}, *d.volume);
    // Focus points placed on another volume mean nothing here.
    for (auto& h : d.scene.halos) h.focus.point = glm::dvec3(0);
    return d;
}

bool openDocument(const QString& path, FileKind kind, const halo::Scene& style, const OpenQuestions& ask,
                  const GpuLimits& gpu, const LoadRunner& run, Document& out, QString* refusal) {
    halo::LoadOptions options;
    const std::string p = path.toStdString();
    const QString name = QFileInfo(path).fileName();
    // A folder of DICOM files holding several series: let the user pick one.
    if (kind == FileKind::Volume && ask.pickSeries &&
        (QFileInfo(path).isDir() || path.endsWith(".dcm", Qt::CaseInsensitive) ||
         QFileInfo(path).fileName().compare("DICOMDIR", Qt::CaseInsensitive) == 0)) {
        std::vector<halo::DicomSeriesInfo> series;
        try {
            series = halo::listDicomSeries(p);
        } catch (const halo::Error&) {
            // Not DICOM after all: the reader says why when it loads.
        }
        if (series.size() > 1) {
            const int i = ask.pickSeries(series);
            if (i < 0 || i >= int(series.size())) return false;
            options.dicomSeries = series[std::size_t(i)].uid;
        }
    }
    Document d;
    if (!run(QObject::tr("Opening %1").arg(name), [&](const Progress& pr) {
            return kind == FileKind::Volume ? loadVolumeDocument(path, style, pr, options) : loadSceneDocument(path, pr);
        }, d))
        return false;
    // Too large for this GPU's 3D textures or memory: offer a downsampled load instead of failing.
    if (kind == FileKind::Volume && gpu.fits && !gpu.fits(d.volume)) {
        int factor = 2;
        try {
            factor = std::max(2, halo::suggestDownsample(halo::probeVolume(p, options), gpu.maxTextureSize,
                                                         std::size_t(4) << 30));
        } catch (const halo::Error&) {
        }
        if (!ask.acceptDownsample || !ask.acceptDownsample(d.volume->dims(), factor)) {
            if (refusal) *refusal = QObject::tr("%1 is too large for this GPU's 3D textures.").arg(path);
            return false;
        }
        options.downsample = factor;
        d = Document{};
        if (!run(QObject::tr("Opening %1 downsampled").arg(name),
                 [&](const Progress& pr) { return loadVolumeDocument(path, style, pr, options); }, d))
            return false;
    }
    out = std::move(d);
    return true;
}

QString openFileFilter() {
    return QObject::tr("Everything Halo Studio opens (*.json *.png *.tif *.tiff *.exr *.jpg *.jpeg *.nrrd *.nhdr *.nii "
                       "*.nii.gz *.hdr *.mha *.mhd *.raw *.dat *.vvd *.dcm DICOMDIR);;"
                       "Scenes (*.json);;Figures with a scene (*.png *.tif *.tiff *.exr *.jpg *.jpeg);;"
                       "Volumes (*.nrrd *.nhdr *.nii *.nii.gz *.hdr *.mha *.mhd *.raw *.dat *.vvd *.dcm DICOMDIR *.tif *.tiff);;"
                       "All files (*)");
}

} // namespace studio
