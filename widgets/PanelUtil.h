#pragma once
// Wiring shared by the panels: an editor's drag brackets the model's interaction, so the edits
// in between merge into one undo step.
#include "SceneModel.h"

namespace studio {

/// Merge keys: edits of different things in one interaction stay separate steps.
enum MergeKey {
    kKeyTransferFunction = 1, kKeyValueInfluence, kKeyDirection, kKeyProfile, kKeyFocus,
    kKeyHaloParam, kKeyRender, kKeyCamera, kKeyClipping, kKeyDepthFade
};

template <class Editor>
void bindInteraction(Editor* editor, SceneModel* model) {
    QObject::connect(editor, &Editor::interactionStarted, model, &SceneModel::beginInteraction);
    QObject::connect(editor, &Editor::interactionFinished, model, &SceneModel::endInteraction);
}

} // namespace studio
