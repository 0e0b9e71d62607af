#include "ExportDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "halo/Error.h"
#include "halo/Image.h"
#include "halo/Layers.h"
#include "halo/PrintSize.h"

namespace studio {

namespace {
constexpr int kMaxPixels = 16384;
} // namespace

ExportDialog::ExportDialog(const ExportOptions& o, double viewAspect, QWidget* parent)
    : QDialog(parent), path_(new QLineEdit(o.path, this)), width_(new QSpinBox(this)), height_(new QSpinBox(this)),
      dpi_(new QSpinBox(this)), printWidth_(new QDoubleSpinBox(this)), printHeight_(new QDoubleSpinBox(this)),
      unit_(new QComboBox(this)), bits_(new QComboBox(this)),
      keepAspect_(new QCheckBox(tr("Keep aspect"), this)),
      transparent_(new QCheckBox(tr("Transparent background (alpha kept; not JPEG)"), this)), viewAspect_(viewAspect) {
    layers_ = new QCheckBox(tr("Layers for a paint program (background, volume, one a halo; .tif or .exr)"), this);
    layers_->setChecked(o.layers);
    layers_->setToolTip(tr("One file with a named layer each, blend mode normal: composited in order they give the "
                           "figure. GIMP: File > Open, 'Open pages as layers' (TIFF). Krita opens the EXR's parts as layers."));
    setWindowTitle(tr("Export figure"));
    width_->setObjectName("ExportWidth");
    height_->setObjectName("ExportHeight");
    printWidth_->setObjectName("ExportPrintWidth");
    printHeight_->setObjectName("ExportPrintHeight");
    dpi_->setObjectName("ExportDpi");
    unit_->setObjectName("ExportUnit");
    keepAspect_->setObjectName("ExportKeepAspect");
    for (QSpinBox* s : {width_, height_}) {
        s->setRange(1, kMaxPixels);
        s->setSuffix(tr(" px"));
    }
    width_->setValue(o.width);
    height_->setValue(o.height);
    aspectW_ = std::max(1, o.width);
    aspectH_ = std::max(1, o.height);
    keepAspect_->setChecked(o.keepAspect);
    keepAspect_->setToolTip(tr("Width and height keep their ratio, in pixels and on paper"));
    dpi_->setRange(1, 10000);
    dpi_->setSuffix(tr(" dpi"));
    dpi_->setValue(o.dpi >= 1 ? int(std::lround(o.dpi)) : 300);
    dpi_->setToolTip(tr("Print resolution, written into the figure; journals ask for 300 dpi (600 or more for line art)"));
    unit_->addItem(tr("mm"), int(PrintUnit::Millimetres));
    unit_->addItem(tr("in"), int(PrintUnit::Inches));
    unit_->setCurrentIndex(o.unit == PrintUnit::Inches ? 1 : 0);
    for (QDoubleSpinBox* s : {printWidth_, printHeight_}) {
        s->setKeyboardTracking(false);  // a width typed digit by digit is one change, not four
        s->setToolTip(tr("The figure's size on paper at the dpi; a column is 85 mm wide, a page 170 mm"));
    }
    unitChanged();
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
    size->addWidget(keepAspect_);
    size->addWidget(fromView);
    auto* print = new QHBoxLayout;
    print->addWidget(printWidth_);
    print->addWidget(printHeight_);
    print->addWidget(unit_);
    print->addWidget(dpi_);
    auto* form = new QFormLayout(this);
    form->addRow(tr("File"), row);
    form->addRow(tr("Size"), size);
    form->addRow(tr("Print size"), print);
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
    connect(width_, &QSpinBox::valueChanged, this, [this] { pixelsEdited(true); });
    connect(height_, &QSpinBox::valueChanged, this, [this] { pixelsEdited(false); });
    connect(printWidth_, &QDoubleSpinBox::valueChanged, this, [this] { printEdited(true); });
    connect(printHeight_, &QDoubleSpinBox::valueChanged, this, [this] { printEdited(false); });
    connect(dpi_, &QSpinBox::valueChanged, this, &ExportDialog::dpiEdited);
    connect(unit_, &QComboBox::currentIndexChanged, this, &ExportDialog::unitChanged);
    connect(keepAspect_, &QCheckBox::toggled, this, [this](bool on) {
        if (!on) return;
        aspectW_ = width_->value();  // the ratio as it is now is the one kept
        aspectH_ = height_->value();
    });
    connect(fromView, &QPushButton::clicked, this, [this] {
        // The window's ratio, kept to 1/100000.
        aspectW_ = std::max(1, int(std::lround(viewAspect_ * 100000)));
        aspectH_ = 100000;
        setPixels(width_->value(), std::clamp(int(std::lround(width_->value() / viewAspect_)), 1, kMaxPixels));
        showPrintSize();
    });
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString p = QFileDialog::getSaveFileName(this, tr("Export figure"), path_->text(),
                                                       tr("PNG (*.png);;TIFF (*.tif *.tiff);;OpenEXR (*.exr);;JPEG (*.jpg *.jpeg)"));
        if (!p.isEmpty()) path_->setText(p);
    });
}

double ExportDialog::unitMm() const {
    return unit_->currentData().toInt() == int(PrintUnit::Inches) ? halo::kMmPerInch : 1.0;
}

QSize ExportDialog::pixelSize() const { return {width_->value(), height_->value()}; }

void ExportDialog::setPixels(int w, int h) {
    const bool was = syncing_;
    syncing_ = true;
    width_->setValue(w);
    height_->setValue(h);
    syncing_ = was;
    emit sizeChanged(pixelSize());
}

void ExportDialog::showPrintSize() {
    const bool was = syncing_;
    syncing_ = true;
    const double perPixel = halo::kMmPerInch / dpi_->value() / unitMm();
    printWidth_->setValue(width_->value() * perPixel);
    printHeight_->setValue(height_->value() * perPixel);
    syncing_ = was;
}

void ExportDialog::pixelsEdited(bool widthSide) {
    if (syncing_) return;
    int w = width_->value(), h = height_->value();
    if (keepAspect_->isChecked()) {
        if (widthSide) h = std::clamp(int(std::lround(double(w) * aspectH_ / aspectW_)), 1, kMaxPixels);
        else w = std::clamp(int(std::lround(double(h) * aspectW_ / aspectH_)), 1, kMaxPixels);
    } else {
        aspectW_ = w;
        aspectH_ = h;
    }
    setPixels(w, h);
    showPrintSize();
}

void ExportDialog::printEdited(bool widthSide) {
    if (syncing_) return;
    halo::PrintSize p;
    p.dpi = dpi_->value();
    const double mm = (widthSide ? printWidth_ : printHeight_)->value() * unitMm();
    (widthSide ? p.widthMm : p.heightMm) = mm;
    if (!keepAspect_->isChecked()) (widthSide ? p.heightMm : p.widthMm) = (widthSide ? printHeight_ : printWidth_)->value() * unitMm();
    int w = 0, h = 0;
    try {
        std::tie(w, h) = halo::printSizePixels(p, aspectW_, aspectH_);
    } catch (const halo::Error&) {
        // Outside the print size's range (under 1 mm, over 65535 pixels): the same rule, and the
        // pixels clamp to the export's limit below.
        w = p.widthMm > 0 ? halo::printPixels(p.widthMm, p.dpi) : 0;
        h = p.heightMm > 0 ? halo::printPixels(p.heightMm, p.dpi) : 0;
        if (w == 0) w = int(std::lround(double(h) * aspectW_ / aspectH_));
        if (h == 0) h = int(std::lround(double(w) * aspectH_ / aspectW_));
    }
    if (!keepAspect_->isChecked()) {
        aspectW_ = std::max(1, w);
        aspectH_ = std::max(1, h);
    }
    setPixels(std::clamp(w, 1, kMaxPixels), std::clamp(h, 1, kMaxPixels));
    // The other side follows; the edited one stays as typed unless the pixels hit their limit.
    const bool was = syncing_;
    syncing_ = true;
    const double perPixel = halo::kMmPerInch / dpi_->value() / unitMm();
    (widthSide ? printHeight_ : printWidth_)->setValue((widthSide ? height_ : width_)->value() * perPixel);
    if ((widthSide ? w : h) > kMaxPixels) (widthSide ? printWidth_ : printHeight_)->setValue(kMaxPixels * perPixel);
    syncing_ = was;
}

void ExportDialog::dpiEdited() {
    if (syncing_) return;
    // The paper size stays; the pixels follow the resolution.
    printEdited(true);  // unlinked, it takes both sides
}

void ExportDialog::unitChanged() {
    const bool inches = unitMm() > 1;
    const bool was = syncing_;
    syncing_ = true;
    for (QDoubleSpinBox* s : {printWidth_, printHeight_}) {
        s->setDecimals(inches ? 3 : 1);
        s->setRange(inches ? 0.001 : 0.1, inches ? 5000 / halo::kMmPerInch : 5000);
        s->setSuffix(inches ? tr(" in") : tr(" mm"));
    }
    syncing_ = was;
    showPrintSize();
}

ExportOptions ExportDialog::options() const {
    ExportOptions o;
    o.path = path_->text();
    o.width = width_->value();
    o.height = height_->value();
    o.bits = bits_->currentData().toInt();
    o.transparent = transparent_->isChecked();
    o.layers = layers_->isChecked();
    o.dpi = dpi_->value();
    o.unit = unitMm() > 1 ? PrintUnit::Inches : PrintUnit::Millimetres;
    o.keepAspect = keepAspect_->isChecked();
    return o;
}

} // namespace studio
