#include "TurntableDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>

#include <algorithm>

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
const struct { const char* code; const char* label; } kSweepParameters[] = {
    {"opacity", QT_TRANSLATE_NOOP("studio::TurntableDialog", "Opacity scale")},
    {"spread", QT_TRANSLATE_NOOP("studio::TurntableDialog", "Spread d")},
    {"focusRadius", QT_TRANSLATE_NOOP("studio::TurntableDialog", "Focus radius (mm)")},
    {"focusPoint", QT_TRANSLATE_NOOP("studio::TurntableDialog", "Focus point (x, y, z mm)")},
};
// "1.5" or, for a point, "x, y, z".
bool parseValue(const QString& text, bool point, glm::dvec3& out) {
    const QStringList parts = text.split(',', Qt::SkipEmptyParts);
    if (parts.size() != (point ? 3 : 1)) return false;
    out = glm::dvec3(0);
    for (int i = 0; i < parts.size(); ++i) {
        bool ok = false;
        out[i] = parts[i].trimmed().toDouble(&ok);
        if (!ok) return false;
    }
    return true;
}
QString valueText(const glm::dvec3& v, bool point) {
    return point ? QString("%1, %2, %3").arg(v.x).arg(v.y).arg(v.z) : QString::number(v.x);
}
} // namespace

TurntableDialog::TurntableDialog(const TurntableOptions& o, QWidget* parent)
    : QDialog(parent), initial_(o), path_(new QLineEdit(o.path, this)), width_(new QSpinBox(this)),
      height_(new QSpinBox(this)), frames_(new QSpinBox(this)), fps_(new QSpinBox(this)), keyFrame_(new QSpinBox(this)),
      axis_(new QComboBox(this)), camera_(new QComboBox(this)), sweepHalo_(new QComboBox(this)),
      sweepParameter_(new QComboBox(this)), degrees_(new QDoubleSpinBox(this)), keysLabel_(new QLabel(this)),
      sweepFrom_(new QLineEdit(this)), sweepTo_(new QLineEdit(this)), keys_(o.turntable.keys) {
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
    camera_->setObjectName("cameraMode");
    camera_->addItem(tr("Turns about an axis"));
    camera_->addItem(tr("Follows keyframes"));
    camera_->setCurrentIndex(keys_.empty() ? 0 : 1);
    form->addRow(tr("Camera"), camera_);
    form->addRow(tr("Turn about"), axis_);
    form->addRow(tr("Whole turn"), degrees_);
    addKeyRows(form);
    addSweepRows(form, o);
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
        if (camera_->currentIndex() == 1 && keys_.empty()) {
            QMessageBox::warning(this, windowTitle(), tr("Add at least one keyframe, or let the camera turn about an axis."));
            return;
        }
        halo::HaloSweep w;
        QString error;
        if (!sweep(w, &error)) {
            QMessageBox::warning(this, windowTitle(), error);
            return;
        }
        accept();
    });
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString p = QFileDialog::getSaveFileName(this, windowTitle(), path_->text(), tr("MP4 video (*.mp4)"));
        if (!p.isEmpty()) path_->setText(isMp4(p) ? p : p + ".mp4");
    });
}

// Keyframes: the view as it is now, at a frame; the camera moves between keys.
void TurntableDialog::addKeyRows(QFormLayout* form) {
    keyFrame_->setObjectName("keyFrame");
    keyFrame_->setRange(0, 99999);
    keyFrame_->setPrefix(tr("frame "));
    auto* addKey = new QPushButton(tr("Add the view as a key"), this);
    addKey->setObjectName("addKey");
    auto* clear = new QPushButton(tr("Clear"), this);
    auto* keyRow = new QHBoxLayout;
    keyRow->addWidget(keyFrame_);
    keyRow->addWidget(addKey);
    keyRow->addWidget(clear);
    keysLabel_->setObjectName("keysLabel");
    keysLabel_->setWordWrap(true);
    form->addRow(tr("Keyframes"), keyRow);
    form->addRow(QString(), keysLabel_);
    connect(addKey, &QPushButton::clicked, this, &TurntableDialog::addKey);
    connect(clear, &QPushButton::clicked, this, &TurntableDialog::clearKeys);
    auto modeChanged = [this] {
        const bool keys = camera_->currentIndex() == 1;
        axis_->setEnabled(!keys);
        degrees_->setEnabled(!keys);
        keyFrame_->setEnabled(keys);
    };
    connect(camera_, &QComboBox::currentIndexChanged, this, modeChanged);
    modeChanged();
    updateKeys();
}

// One halo setting swept from the first frame to the last.
void TurntableDialog::addSweepRows(QFormLayout* form, const TurntableOptions& o) {
    sweepHalo_->setObjectName("sweepHalo");
    sweepHalo_->addItem(tr("None"), -1);
    for (int i = 0; i < o.haloNames.size(); ++i) sweepHalo_->addItem(QString("%1. %2").arg(i + 1).arg(o.haloNames[i]), i);
    sweepParameter_->setObjectName("sweepParameter");
    for (const auto& p : kSweepParameters) sweepParameter_->addItem(tr(p.label), QString(p.code));
    sweepFrom_->setObjectName("sweepFrom");
    sweepTo_->setObjectName("sweepTo");
    sweepFrom_->setText("0");
    sweepTo_->setText("1");
    if (!o.turntable.sweeps.empty()) {
        const halo::HaloSweep& w = o.turntable.sweeps.front();
        sweepHalo_->setCurrentIndex(std::max(0, sweepHalo_->findData(w.halo)));
        sweepParameter_->setCurrentIndex(std::max(0, sweepParameter_->findData(QString::fromStdString(w.parameter))));
        sweepFrom_->setText(valueText(w.from, w.parameter == "focusPoint"));
        sweepTo_->setText(valueText(w.to, w.parameter == "focusPoint"));
    }
    auto* sweepRow = new QHBoxLayout;
    sweepRow->addWidget(sweepHalo_);
    sweepRow->addWidget(sweepParameter_);
    auto* range = new QHBoxLayout;
    range->addWidget(new QLabel(tr("from"), this));
    range->addWidget(sweepFrom_);
    range->addWidget(new QLabel(tr("to"), this));
    range->addWidget(sweepTo_);
    form->addRow(tr("Sweep"), sweepRow);
    form->addRow(QString(), range);
    auto sweepChanged = [this] {
        const bool on = sweepHalo_->currentData().toInt() >= 0;
        for (QWidget* w : std::initializer_list<QWidget*>{sweepParameter_, sweepFrom_, sweepTo_}) w->setEnabled(on);
    };
    connect(sweepHalo_, &QComboBox::currentIndexChanged, this, sweepChanged);
    sweepChanged();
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
    o.turntable.keys = camera_->currentIndex() == 1 ? keys_ : std::vector<halo::CameraKey>{};
    o.turntable.sweeps.clear();
    halo::HaloSweep w;
    if (sweepHalo_->currentData().toInt() >= 0 && sweep(w, nullptr)) o.turntable.sweeps.push_back(w);
    o.camera = initial_.camera;
    o.haloNames = initial_.haloNames;
    return o;
}

bool TurntableDialog::sweep(halo::HaloSweep& w, QString* error) const {
    w.halo = sweepHalo_->currentData().toInt();
    if (w.halo < 0) return true;
    w.parameter = sweepParameter_->currentData().toString().toStdString();
    const bool point = w.parameter == "focusPoint";
    for (auto [field, value] : {std::pair{sweepFrom_, &w.from}, std::pair{sweepTo_, &w.to}})
        if (!parseValue(field->text(), point, *value)) {
            if (error) *error = point ? tr("Sweep: '%1' is not a point x, y, z (mm).").arg(field->text())
                                      : tr("Sweep: '%1' is not a number.").arg(field->text());
            return false;
        }
    return true;
}

void TurntableDialog::addKey() {
    halo::CameraKey k{keyFrame_->value(), initial_.camera, ""};
    auto at = std::find_if(keys_.begin(), keys_.end(), [&](const halo::CameraKey& e) { return e.frame >= k.frame; });
    if (at != keys_.end() && at->frame == k.frame) *at = k;
    else keys_.insert(at, k);
    camera_->setCurrentIndex(1);
    keyFrame_->setValue(std::min(frames_->value() - 1, k.frame + std::max(1, frames_->value() / 4)));
    updateKeys();
}

void TurntableDialog::clearKeys() {
    keys_.clear();
    updateKeys();
}

void TurntableDialog::updateKeys() {
    if (keys_.empty()) {
        keysLabel_->setText(tr("No keys. Close the dialog, set up the view, reopen it and add the view at a frame."));
        return;
    }
    QStringList frames;
    for (const halo::CameraKey& k : keys_) frames << QString::number(k.frame);
    keysLabel_->setText(tr("%n key(s), at frame %1", "", int(keys_.size())).arg(frames.join(", ")));
}

} // namespace studio
