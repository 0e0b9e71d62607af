#pragma once
// Dock content: cutaways. The crop box as fractions of the volume's box along i, j, k, and up to
// six clip planes: add one facing the viewer through the camera's target, move it along its
// normal, turn it to face the viewer again, switch it off, remove it. Every change is one undo
// step (a drag merges).
#include <QWidget>

class QCheckBox;
class QListWidget;
class QPushButton;

namespace studio {

class DragField;
class SceneModel;

class ClippingPanel : public QWidget {
    Q_OBJECT
public:
    explicit ClippingPanel(SceneModel* model, QWidget* parent = nullptr);
    /// The plane selected in the list, or -1.
    int currentPlane() const;

signals:
    /// "Drag in the view": the view's Cut tool, whose handles move the box's faces and the cuts.
    void dragInViewRequested();

private:
    void refresh();

    SceneModel* model_;
    DragField* crop_[6];  // lo i, j, k, hi i, j, k
    QListWidget* planes_;
    DragField* offset_;
    QPushButton *add_, *face_, *remove_, *resetCrop_, *dragInView_;
    QCheckBox* cutFaceHalos_;
};

} // namespace studio
