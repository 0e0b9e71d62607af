#pragma once
// Export figure: file, size independent of the window, bits, transparent background.
#include <QDialog>

class QCheckBox;
class QComboBox;
class QLineEdit;
class QSpinBox;

namespace studio {

struct ExportOptions {
    QString path;
    int width = 1024, height = 1024;
    int bits = 8;
    bool transparent = false;
    /// One file with named layers (background, volume, a layer a halo): TIFF pages or EXR parts.
    bool layers = false;
};

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    ExportDialog(const ExportOptions& initial, double viewAspect, QWidget* parent = nullptr);
    ExportOptions options() const;

private:
    QLineEdit* path_;
    QCheckBox* layers_;
    QSpinBox *width_, *height_;
    QComboBox* bits_;
    QCheckBox* transparent_;
    double aspect_;
};

} // namespace studio
