#pragma once
// One undo step: the scene before and after. Whole-scene snapshots are small (curves and a few
// numbers; the voxels are not part of a Scene) and make every undo exact.
#include <QUndoCommand>

#include "halo/Scene.h"

namespace studio {

class SceneModel;

class SceneCommand : public QUndoCommand {
public:
    /// `serial` identifies the interaction the edit belongs to (0: none, never merges).
    SceneCommand(SceneModel* model, const QString& text, halo::Scene before, halo::Scene after,
                 int serial, int mergeKey);

    void undo() override;
    void redo() override;
    int id() const override { return serial_ != 0 && key_ != 0 ? 1 : -1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    SceneModel* model_;
    halo::Scene before_, after_;
    int serial_, key_;
};

} // namespace studio
