#pragma once
// The document the docks edit: a halo::Scene, its volume, and the one undo stack. Every edit goes
// through edit(), which records the scene before and after as one undoable step; edits made
// between beginInteraction() and endInteraction() (a drag) with the same key merge into one.
#include <functional>
#include <memory>

#include <QObject>
#include <QString>

#include "halo/LabelMap.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

class QUndoStack;

namespace studio {

class SceneModel : public QObject {
    Q_OBJECT
public:
    explicit SceneModel(QObject* parent = nullptr);
    ~SceneModel() override;

    const halo::Scene& scene() const { return scene_; }
    const std::shared_ptr<const halo::Volume>& volume() const { return volume_; }
    /// The label map loaded for the scene's LabelSettings::path (null: none). Frames use it while
    /// the scene names it (an undone "Open label map" leaves it loaded, unused).
    const std::shared_ptr<const halo::LabelMap>& labels() const { return labels_; }
    /// The label map when the scene uses it, else null.
    const halo::LabelMap* activeLabels() const {
        return labels_ && scene_.labels.path == labels_->path ? labels_.get() : nullptr;
    }
    /// A label map was loaded (for the scene's path; the caller records the path as an edit).
    void setLabels(std::shared_ptr<const halo::LabelMap> labels);
    QUndoStack* undoStack() const { return undo_; }

    /// Replaces the whole document (a file was opened): clears the undo history, marks it clean.
    void setDocument(const halo::Scene& scene, std::shared_ptr<const halo::Volume> volume,
                     std::shared_ptr<const halo::LabelMap> labels = nullptr);

    /// Applies `change` to a copy of the scene and pushes it as one undo step named `text`.
    /// Nothing is pushed when the scene does not change. Inside an interaction, edits with the
    /// same non-zero `mergeKey` merge into the step the interaction started.
    void edit(const QString& text, const std::function<void(halo::Scene&)>& change, int mergeKey = 0);
    /// edit() on the halo at `index`; ignored when there is no such halo.
    void editHalo(int index, const QString& text, const std::function<void(halo::HaloParams&)>& change,
                  int mergeKey = 0);
    /// edit() on the current halo.
    void editCurrentHalo(const QString& text, const std::function<void(halo::HaloParams&)>& change,
                         int mergeKey = 0);

    /// A drag or other continuous gesture starts/ends. Nested calls count.
    void beginInteraction();
    void endInteraction();
    bool interacting() const { return interactionDepth_ > 0; }

    /// The halo the halo docks show; -1 when there are none.
    int currentHalo() const { return currentHalo_; }
    void setCurrentHalo(int index);
    const halo::HaloParams* currentHaloParams() const;

    /// Used by the undo commands: sets the scene without recording a step.
    void restore(const halo::Scene& scene);

signals:
    void sceneChanged();
    void volumeChanged();
    void labelsChanged();
    void currentHaloChanged(int index);
    void interactionChanged(bool interacting);

private:
    void clampCurrentHalo();
    /// A colour volume's scalar values made again from its colours when the scene's
    /// VolumeSource::colorScalar changed (an edit, its undo or redo).
    void followColorScalar();

    halo::Scene scene_;
    std::shared_ptr<const halo::Volume> volume_;
    halo::ColorScalar volumeScalar_ = halo::ColorScalar::Luminance;  ///< what volume_'s values are made of
    std::shared_ptr<const halo::LabelMap> labels_;
    QUndoStack* undo_;
    int currentHalo_ = -1;
    int interactionDepth_ = 0;
    int interactionSerial_ = 0;  ///< 0 outside an interaction
    int serialCounter_ = 0;
};

} // namespace studio
