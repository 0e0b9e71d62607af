#pragma once
// Dock content: the scene's halos (up to four) and the numeric parameters of the current one.
#include <QWidget>

class QComboBox;
class QListWidget;
class QToolButton;

namespace studio {

class DragField;
class SceneModel;

class HalosPanel : public QWidget {
    Q_OBJECT
public:
    explicit HalosPanel(SceneModel* model, QWidget* parent = nullptr);
    QListWidget* list() const { return list_; }

    void addHalo();
    void duplicateHalo();
    void removeHalo();
    void moveHalo(int delta);

private:
    void refresh();

    SceneModel* model_;
    QListWidget* list_;
    QToolButton *add_, *dup_, *remove_, *up_, *down_;
    QComboBox* type_;
    DragField *spread_, *alpha_, *beta_, *gradScale_, *opacity_;
    bool refreshing_ = false;
};

} // namespace studio
