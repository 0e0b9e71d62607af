#include "SceneCommand.h"

#include "SceneModel.h"

namespace studio {

SceneCommand::SceneCommand(SceneModel* model, const QString& text, halo::Scene before,
                           halo::Scene after, int serial, int mergeKey)
    : QUndoCommand(text), model_(model), before_(std::move(before)), after_(std::move(after)),
      serial_(serial), key_(mergeKey) {}

void SceneCommand::undo() { model_->restore(before_); }

void SceneCommand::redo() { model_->restore(after_); }

bool SceneCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const SceneCommand*>(other);
    if (!o || o->serial_ != serial_ || o->key_ != key_ || serial_ == 0) return false;
    after_ = o->after_;
    // A drag that ends where it began is no step at all.
    if (after_ == before_) setObsolete(true);
    return true;
}

} // namespace studio
