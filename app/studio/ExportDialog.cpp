#include "ExportDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>

#include <cmath>

#include "halo/Image.h"
#include "halo/Layers.h"

namespace studio {

ExportDialog::ExportDialog(const ExportOptions& o, double viewAspect, QWidget* parent)
    : QDialog(parent), path_(new QLineEdit(o.path, this)), width_(new QSpinBox(this)), height_(new QSpinBox(this)),
      bits_(new QComboBox(this)), transparent_(new QCheckBox(tr("Transparent background (alpha kept; not JPEG)"), this)),
      aspect_(viewAspect) {
    layers_ = new QCheckBox(tr("Layers for a paint program (background, volume, one a halo; .tif or .exr)"), this);
    layers_->setChecked(o.layers);
    layers_->setToolTip(tr("One file with a named layer each, blend mode normal: composited in order they give the "
                           "figure. GIMP: File > Open, 'Open pages as layers' (TIFF). Krita opens the EXR's parts as layers."));
    setWindowTitle(tr("Export figure"));
    for (QSpinBox* s : {width_, height_}) {
        s->setRange(1, 16384);
        s->setSuffix(tr(" px"));
    }
    width_->setValue(o.width);
    height_->setValue(o.height);
    bits_->addItem(tr("8 bits per channel"), 8);
    bits_->addItem(tr("16 bits per channel (PNG, TIFF)"), 16);
    bits_->setCurrentIndex(o.bits == 16 ? 1 : 0);
    transparent_->setChecked(o.transparent);
    auto* browse = new QPushButton(tr("Browse…"), this);
    auto* fromView = new QPushButton(tr("Window's aspect"), this);
    auto* row = new QHBoxLayout;
    row->addWidget(path_, 1);
    row->addWidget(browse);
    auto* size = new QHBoxLayout;
    size->addWidget(width_);
    size->addWidget(height_);
    size->addWidget(fromView);
    auto* form = new QFormLayout(this);
    form->addRow(tr("File"), row);
    form->addRow(tr("Size"), size);
    form->addRow(tr("Depth"), bits_);
    form->addRow(transparent_);
    form->addRow(layers_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        if (!halo::isSupportedImageExtension(path_->text().toStdString())) {
            QMessageBox::warning(this, windowTitle(), tr("Name the file with .png, .tif, .exr or .jpg."));
            return;
        }
        if (layers_->isChecked() && !halo::isLayeredImageExtension(path_->text().toStdString())) {
            QMessageBox::warning(this, windowTitle(), tr("Layers go into a .tif or an .exr file."));
            return;
        }
        accept();
    });
    connect(fromView, &QPushButton::clicked, this,
            [this] { height_->setValue(std::max(1, int(std::lround(width_->value() / aspect_)))); });
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString p = QFileDialog::getSaveFileName(this, tr("Export figure"), path_->text(),
                                                       tr("PNG (*.png);;TIFF (*.tif *.tiff);;OpenEXR (*.exr);;JPEG (*.jpg *.jpeg)"));
        if (!p.isEmpty()) path_->setText(p);
    });
}

ExportOptions ExportDialog::options() const {
    ExportOptions o;
    o.path = path_->text();
    o.width = width_->value();
    o.height = height_->value();
    o.bits = bits_->currentData().toInt();
    o.transparent = transparent_->isChecked();
    o.layers = layers_->isChecked();
    return o;
}

} // namespace studio
