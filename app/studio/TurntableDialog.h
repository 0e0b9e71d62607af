#pragma once
// File ▸ Export turntable…: where the animation goes (an .mp4 or a frame pattern), its size,
// frames, axis, turn and frame rate. Rendering is MainWindow::exportTurntable's.
#include <QDialog>

#include "halo/Animation.h"

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace studio {

struct TurntableOptions {
    QString path;
    int width = 512, height = 512;
    halo::Turntable turntable;
};

class TurntableDialog : public QDialog {
    Q_OBJECT
public:
    TurntableDialog(const TurntableOptions& initial, QWidget* parent = nullptr);
    TurntableOptions options() const;

private:
    QLineEdit* path_;
    QSpinBox *width_, *height_, *frames_, *fps_;
    QComboBox* axis_;
    QDoubleSpinBox* degrees_;
};

} // namespace studio
