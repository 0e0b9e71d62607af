#include "TurntableDialog.h"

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

namespace studio {

namespace {
const struct { const char* code; const char* label; } kAxes[] = {
    {"up", QT_TRANSLATE_NOOP("studio::TurntableDialog", "The view's up")},
    {"S", QT_TRANSLATE_NOOP("studio::TurntableDialog", "Superior (S)")},
    {"I", QT_TRANSLATE_NOOP("studio::TurntableDialog", "Inferior (I)")},
    {"L", QT_TRANSLATE_NOOP("studio::TurntableDialog", "Left (L)")},
    {"R", QT_TRANSLATE_NOOP("studio::TurntableDialog", "Right (R)")},
    {"P", QT_TRANSLATE_NOOP("studio::TurntableDialog", "Posterior (P)")},
    {"A", QT_TRANSLATE_NOOP("studio::TurntableDialog", "Anterior (A)")},
};
bool isMp4(const QString& p) { return halo::isVideoPath(p.toStdString()); }
} // namespace

TurntableDialog::TurntableDialog(const TurntableOptions& o, QWidget* parent)
    : QDialog(parent), path_(new QLineEdit(o.path, this)), width_(new QSpinBox(this)), height_(new QSpinBox(this)),
      frames_(new QSpinBox(this)), fps_(new QSpinBox(this)), axis_(new QComboBox(this)), degrees_(new QDoubleSpinBox(this)) {
    setWindowTitle(tr("Export turntable"));
    for (QSpinBox* s : {width_, height_}) {
        s->setRange(2, 4096);
        s->setSuffix(tr(" px"));
    }
    width_->setValue(o.width);
    height_->setValue(o.height);
    frames_->setRange(1, 100000);
    frames_->setValue(o.turntable.frames);
    fps_->setRange(1, 240);
    fps_->setValue(o.turntable.fps);
    fps_->setSuffix(tr(" frames/s"));
    degrees_->setRange(-3600, 3600);
    degrees_->setDecimals(1);
    degrees_->setValue(o.turntable.degrees);
    degrees_->setSuffix(tr("°"));
    for (const auto& a : kAxes) {
        axis_->addItem(tr(a.label), QString(a.code));
        if (o.turntable.axis == a.code) axis_->setCurrentIndex(axis_->count() - 1);
    }
    path_->setToolTip(tr("An .mp4 (H.264), or a frame pattern such as frames/turn_%04d.png (each frame keeps its scene)"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    auto* row = new QHBoxLayout;
    row->addWidget(path_, 1);
    row->addWidget(browse);
    auto* size = new QHBoxLayout;
    size->addWidget(width_);
    size->addWidget(height_);
    auto* form = new QFormLayout(this);
    form->addRow(tr("File"), row);
    form->addRow(tr("Size"), size);
    form->addRow(tr("Frames"), frames_);
    form->addRow(tr("Turn about"), axis_);
    form->addRow(tr("Whole turn"), degrees_);
    form->addRow(tr("Frame rate (video)"), fps_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        const QString p = path_->text();
        if (!isMp4(p) && !halo::isFramePattern(p.toStdString())) {
            QMessageBox::warning(this, windowTitle(), tr("Name an .mp4 file, or a frame pattern with %04d and an image "
                                                         "extension (e.g. frames/turn_%04d.png)."));
            return;
        }
        if (isMp4(p) && (width_->value() % 2 || height_->value() % 2)) {
            QMessageBox::warning(this, windowTitle(), tr("An MP4 needs an even width and height."));
            return;
        }
        accept();
    });
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString p = QFileDialog::getSaveFileName(this, windowTitle(), path_->text(), tr("MP4 video (*.mp4)"));
        if (!p.isEmpty()) path_->setText(isMp4(p) ? p : p + ".mp4");
    });
}

TurntableOptions TurntableDialog::options() const {
    TurntableOptions o;
    o.path = path_->text();
    o.width = width_->value();
    o.height = height_->value();
    o.turntable.frames = frames_->value();
    o.turntable.fps = fps_->value();
    o.turntable.degrees = degrees_->value();
    o.turntable.axis = axis_->currentData().toString().toStdString();
    return o;
}

} // namespace studio
