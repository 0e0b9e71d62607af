#pragma once
// File ▸ Export turntable…: where the animation goes (an .mp4 or a frame pattern), its size,
// frames and frame rate; the camera turned about an axis or following keyframes (each the view
// at the time it was added); optionally a halo setting swept over the frames. Rendering is
// MainWindow::exportTurntable's.
#include <QDialog>

#include "halo/Animation.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace studio {

struct TurntableOptions {
    QString path;
    int width = 512, height = 512;
    halo::Turntable turntable;  ///< with its keys and sweeps
    // What the dialog offers (not exported): the view's camera for a new key, the halos' names.
    halo::Camera camera;
    QStringList haloNames;
};

class TurntableDialog : public QDialog {
    Q_OBJECT
public:
    TurntableDialog(const TurntableOptions& initial, QWidget* parent = nullptr);
    TurntableOptions options() const;
    /// Adds the view's camera as a key at the key frame field's frame (replacing one there).
    void addKey();
    void clearKeys();

private:
    void addKeyRows(QFormLayout* form);
    void addSweepRows(QFormLayout* form, const TurntableOptions& o);
    void updateKeys();
    /// The sweep the fields describe (false with a message when a number does not parse).
    bool sweep(halo::HaloSweep& out, QString* error) const;

    TurntableOptions initial_;
    QLineEdit* path_;
    QSpinBox *width_, *height_, *frames_, *fps_, *keyFrame_;
    QComboBox *axis_, *camera_, *sweepHalo_, *sweepParameter_;
    QDoubleSpinBox* degrees_;
    QLabel* keysLabel_;
    QLineEdit *sweepFrom_, *sweepTo_;
    std::vector<halo::CameraKey> keys_;
};

} // namespace studio
