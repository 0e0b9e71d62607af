#pragma once
// Wiring shared by the panels: an editor's drag brackets the model's interaction, so the edits
// in between merge into one undo step.
#include <QLabel>

#include "SceneModel.h"

namespace studio {

/// Merge keys: edits of different things in one interaction stay separate steps.
enum MergeKey {
    kKeyTransferFunction = 1, kKeyValueInfluence, kKeyDirection, kKeyProfile, kKeyFocus,
    kKeyHaloParam, kKeyRender, kKeyCamera, kKeyClipping, kKeyDepthFade
};

/// The current halo's name above a panel: wrapped, so a long halo name never widens the dock
/// (and narrows the view).
inline void setUpHaloTitle(QLabel* title) {
    title->setWordWrap(true);
    title->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
}

template <class Editor>
void bindInteraction(Editor* editor, SceneModel* model) {
    QObject::connect(editor, &Editor::interactionStarted, model, &SceneModel::beginInteraction);
    QObject::connect(editor, &Editor::interactionFinished, model, &SceneModel::endInteraction);
}

} // namespace studio
