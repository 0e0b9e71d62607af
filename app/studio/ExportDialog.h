#pragma once
// Export figure: file, size independent of the window (in pixels, or as a print size in mm or
// inches at a dpi), bits, transparent background.
#include <QDialog>
#include <QSize>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace studio {

enum class PrintUnit { Millimetres, Inches };

struct ExportOptions {
    QString path;
    int width = 1024, height = 1024;
    int bits = 8;
    bool transparent = false;
    /// One file with named layers (background, volume, a layer a halo): TIFF pages or EXR parts.
    bool layers = false;
    /// Print resolution written into the figure (halo::ImageWriteOptions::dpi); 0 writes none.
    /// The dialog always sets one (300 by default).
    double dpi = 0;
    /// How the dialog shows the print size (the pixels are what counts).
    PrintUnit unit = PrintUnit::Millimetres;
    /// Width and height keep their ratio when one of them changes.
    bool keepAspect = true;
};

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    ExportDialog(const ExportOptions& initial, double viewAspect, QWidget* parent = nullptr);
    ExportOptions options() const;
    QSize pixelSize() const;

signals:
    /// The figure's size in pixels changed (the view shows its frame).
    void sizeChanged(QSize pixels);

private:
    void pixelsEdited(bool widthSide);
    void printEdited(bool widthSide);
    void dpiEdited();
    void unitChanged();
    /// Shows the print size of the pixels at the dpi, in the unit.
    void showPrintSize();
    /// Sets the pixels (signals blocked from feeding back) and emits sizeChanged.
    void setPixels(int w, int h);
    double unitMm() const;

    QLineEdit* path_;
    QCheckBox* layers_;
    QSpinBox *width_, *height_, *dpi_;
    QDoubleSpinBox *printWidth_, *printHeight_;
    QComboBox *unit_, *bits_;
    QCheckBox *keepAspect_, *transparent_;
    double viewAspect_;
    int aspectW_ = 1, aspectH_ = 1;  // the ratio the linked sides keep
    bool syncing_ = false;
};

} // namespace studio
