#include "AnnotationsPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "SceneModel.h"

namespace studio {

namespace {
constexpr halo::FigureCorner kCorners[] = {halo::FigureCorner::Auto, halo::FigureCorner::BottomRight,
                                           halo::FigureCorner::BottomLeft, halo::FigureCorner::TopRight,
                                           halo::FigureCorner::TopLeft};
} // namespace

AnnotationsPanel::AnnotationsPanel(SceneModel* model, QWidget* parent)
    : QWidget(parent), model_(model), scaleBar_(new QCheckBox(tr("Scale bar"), this)),
      length_(new QDoubleSpinBox(this)), corner_(new QComboBox(this)),
      letters_(new QCheckBox(tr("Orientation letters at the edges"), this)), note_(new QLabel(this)) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    lay->addWidget(scaleBar_);
    auto* form = new QFormLayout;
    length_->setRange(0.1, 10000);
    length_->setDecimals(1);
    length_->setSuffix(tr(" mm"));
    length_->setValue(50);
    length_->setObjectName("scaleBarLength");
    form->addRow(tr("Length"), length_);
    corner_->addItems({tr("Auto (where the figure is not)"), tr("Bottom right"), tr("Bottom left"), tr("Top right"),
                       tr("Top left")});
    form->addRow(tr("Corner"), corner_);
    lay->addLayout(form);
    lay->addWidget(letters_);
    note_->setWordWrap(true);
    lay->addWidget(note_);
    lay->addStretch(1);

    connect(scaleBar_, &QCheckBox::toggled, this, [this](bool on) {
        const double mm = on ? length_->value() : 0.0;
        if (model_->scene().annotations.scaleBarMm == mm) return;
        model_->edit(on ? tr("Scale bar on") : tr("Scale bar off"), [mm](halo::Scene& s) { s.annotations.scaleBarMm = mm; });
    });
    connect(length_, &QDoubleSpinBox::valueChanged, this, [this](double mm) {
        if (!scaleBar_->isChecked() || model_->scene().annotations.scaleBarMm == mm) return;
        model_->edit(tr("Scale bar length"), [mm](halo::Scene& s) { s.annotations.scaleBarMm = mm; }, /*mergeKey*/ 0x5ca1e);
    });
    connect(corner_, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (i < 0 || model_->scene().annotations.scaleBarCorner == kCorners[i]) return;
        model_->edit(tr("Scale bar corner"), [i](halo::Scene& s) { s.annotations.scaleBarCorner = kCorners[i]; });
    });
    connect(letters_, &QCheckBox::toggled, this, [this](bool on) {
        if (model_->scene().annotations.orientationLetters == on) return;
        model_->edit(on ? tr("Orientation letters on") : tr("Orientation letters off"),
                     [on](halo::Scene& s) { s.annotations.orientationLetters = on; });
    });
    connect(model_, &SceneModel::sceneChanged, this, &AnnotationsPanel::refresh);
    connect(model_, &SceneModel::volumeChanged, this, &AnnotationsPanel::refresh);
    refresh();
}

void AnnotationsPanel::refresh() {
    const halo::Annotations& a = model_->scene().annotations;
    {
        const QSignalBlocker b1(scaleBar_), b2(length_), b3(corner_), b4(letters_);
        scaleBar_->setChecked(a.scaleBarMm > 0);
        if (a.scaleBarMm > 0) length_->setValue(a.scaleBarMm);
        for (int i = 0; i < int(std::size(kCorners)); ++i)
            if (kCorners[i] == a.scaleBarCorner) corner_->setCurrentIndex(i);
        letters_->setChecked(a.orientationLetters);
    }
    length_->setEnabled(a.scaleBarMm > 0);
    corner_->setEnabled(a.scaleBarMm > 0);
    const bool perspective = model_->scene().camera.projection == halo::Projection::Perspective;
    const bool known = !model_->volume() || halo::sceneOrientationKnown(model_->scene(), *model_->volume());
    QStringList notes;
    if (a.scaleBarMm > 0 && perspective) notes << tr("Perspective view: the bar is exact at the focus depth only.");
    if (a.orientationLetters && !known) notes << tr("The scan stores no orientation: letters are left out until it is set.");
    note_->setText(notes.join("\n"));
    note_->setVisible(!notes.isEmpty());
}

} // namespace studio
