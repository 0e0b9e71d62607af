#include "SceneModel.h"

#include "SceneCommand.h"

#include <QUndoStack>

namespace studio {

SceneModel::SceneModel(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)) {}

SceneModel::~SceneModel() = default;

void SceneModel::setLabels(std::shared_ptr<const halo::LabelMap> labels) {
    labels_ = std::move(labels);
    emit labelsChanged();
}

void SceneModel::setDocument(const halo::Scene& scene, std::shared_ptr<const halo::Volume> volume,
                             std::shared_ptr<const halo::LabelMap> labels) {
    undo_->clear();
    const bool newVolume = volume != volume_, newLabels = labels != labels_;
    scene_ = scene;
    volume_ = std::move(volume);
    volumeScalar_ = scene_.volume.colorScalar;  // what the volume was loaded with
    labels_ = std::move(labels);
    clampCurrentHalo();
    if (currentHalo_ < 0 && !scene_.halos.empty()) currentHalo_ = 0;
    undo_->setClean();
    if (newVolume) emit volumeChanged();
    if (newLabels) emit labelsChanged();
    emit sceneChanged();
    emit currentHaloChanged(currentHalo_);
}

void SceneModel::edit(const QString& text, const std::function<void(halo::Scene&)>& change, int mergeKey) {
    halo::Scene after = scene_;
    change(after);
    if (after.halos.size() > std::size_t(halo::kMaxHalos)) after.halos.resize(halo::kMaxHalos);
    if (after == scene_) return;
    undo_->push(new SceneCommand(this, text, scene_, std::move(after), interactionSerial_, mergeKey));
}

void SceneModel::editHalo(int index, const QString& text,
                          const std::function<void(halo::HaloParams&)>& change, int mergeKey) {
    if (index < 0 || index >= int(scene_.halos.size())) return;
    edit(text, [&](halo::Scene& s) { change(s.halos[std::size_t(index)]); }, mergeKey);
}

void SceneModel::editCurrentHalo(const QString& text,
                                 const std::function<void(halo::HaloParams&)>& change, int mergeKey) {
    editHalo(currentHalo_, text, change, mergeKey);
}

void SceneModel::beginInteraction() {
    if (interactionDepth_++ == 0) {
        interactionSerial_ = ++serialCounter_;
        emit interactionChanged(true);
    }
}

void SceneModel::endInteraction() {
    if (interactionDepth_ == 0) return;
    if (--interactionDepth_ == 0) {
        interactionSerial_ = 0;
        emit interactionChanged(false);
    }
}

void SceneModel::setCurrentHalo(int index) {
    if (index < -1 || index >= int(scene_.halos.size()) || index == currentHalo_) return;
    currentHalo_ = index;
    emit currentHaloChanged(currentHalo_);
}

const halo::HaloParams* SceneModel::currentHaloParams() const {
    if (currentHalo_ < 0 || currentHalo_ >= int(scene_.halos.size())) return nullptr;
    return &scene_.halos[std::size_t(currentHalo_)];
}

void SceneModel::restore(const halo::Scene& scene) {
    scene_ = scene;
    const int before = currentHalo_;
    clampCurrentHalo();
    followColorScalar();
    emit sceneChanged();
    if (currentHalo_ != before) emit currentHaloChanged(currentHalo_);
}

void SceneModel::followColorScalar() {
    if (!volume_ || !volume_->hasColor() || scene_.volume.colorScalar == volumeScalar_) return;
    auto v = std::make_shared<halo::Volume>(*volume_);
    v->deriveScalarFromColor(scene_.volume.colorScalar);
    volume_ = std::move(v);
    volumeScalar_ = scene_.volume.colorScalar;
    emit volumeChanged();
}

void SceneModel::clampCurrentHalo() {
    const int n = int(scene_.halos.size());
    if (currentHalo_ >= n) currentHalo_ = n - 1;
    if (currentHalo_ < 0 && n > 0) currentHalo_ = 0;
}

} // namespace studio
