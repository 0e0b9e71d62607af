#include "ClippingPanel.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <glm/gtc/quaternion.hpp>

#include "DragField.h"
#include "PanelUtil.h"

namespace studio {

namespace {
constexpr const char* kAxisNames[3] = {"i", "j", "k"};
} // namespace

ClippingPanel::ClippingPanel(SceneModel* model, QWidget* parent)
    : QWidget(parent), model_(model), planes_(new QListWidget(this)),
      offset_(new DragField(tr("offset along the normal (mm)"), -2000, 2000, 1, this)),
      add_(new QPushButton(tr("Add cut"), this)), face_(new QPushButton(tr("Face the viewer"), this)),
      remove_(new QPushButton(tr("Remove"), this)), resetCrop_(new QPushButton(tr("Whole volume"), this)),
      dragInView_(new QPushButton(tr("Drag in the view (C)"), this)),
      cutFaceHalos_(new QCheckBox(tr("Cut faces emit halos"), this)) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    lay->addWidget(new QLabel(tr("Crop box (fractions of the volume along its axes)"), this));
    auto* form = new QFormLayout;
    for (int k = 0; k < 6; ++k) {
        const int axis = k % 3;
        const bool hi = k >= 3;
        crop_[k] = new DragField(tr("%1 %2").arg(kAxisNames[axis], hi ? tr("to") : tr("from")), 0, 1, 3, this);
        crop_[k]->setStep(0.002);
        bindInteraction(crop_[k], model_);
        connect(crop_[k], &DragField::valueEdited, this, [this, axis, hi](double v) {
            model_->edit(tr("Crop box"), [&](halo::Scene& s) {
                glm::dvec3& lo = s.clipping.cropLo;
                glm::dvec3& up = s.clipping.cropHi;
                // Keep at least 1% of the box between the two faces.
                if (hi) up[axis] = std::clamp(v, lo[axis] + 0.01, 1.0);
                else lo[axis] = std::clamp(v, 0.0, up[axis] - 0.01);
            }, kKeyRender);
        });
    }
    for (int axis = 0; axis < 3; ++axis) {
        auto* row = new QHBoxLayout;
        row->addWidget(crop_[axis]);
        row->addWidget(crop_[axis + 3]);
        form->addRow(row);
    }
    lay->addLayout(form);
    auto* cropButtons = new QHBoxLayout;
    cropButtons->addWidget(resetCrop_);
    cropButtons->addWidget(dragInView_);
    lay->addLayout(cropButtons);
    dragInView_->setToolTip(tr("Handles in the view: drag a face of the crop box or a cut along its normal"));
    connect(dragInView_, &QPushButton::clicked, this, &ClippingPanel::dragInViewRequested);
    lay->addWidget(new QLabel(tr("Clip planes (each cuts away the side its normal points to)"), this));
    lay->addWidget(planes_, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(add_);
    buttons->addWidget(face_);
    buttons->addWidget(remove_);
    lay->addLayout(buttons);
    lay->addWidget(offset_);
    cutFaceHalos_->setToolTip(tr("Off: what a cut (the volume's box, the crop box, a plane) slices through draws no "
                                 "halo along the cut. On: cut edges seed halos like any other contour."));
    lay->addWidget(cutFaceHalos_);
    connect(cutFaceHalos_, &QCheckBox::toggled, this, [this](bool on) {
        if (model_->scene().clipping.cutFaceHalos == on) return;
        model_->edit(on ? tr("Cut faces emit halos") : tr("Cut faces emit no halos"),
                     [&](halo::Scene& s) { s.clipping.cutFaceHalos = on; });
    });
    offset_->setStep(0.5);
    bindInteraction(offset_, model_);

    connect(resetCrop_, &QPushButton::clicked, this, [this] {
        model_->edit(tr("Whole volume"), [](halo::Scene& s) {
            s.clipping.cropLo = glm::dvec3(0);
            s.clipping.cropHi = glm::dvec3(1);
        });
    });
    // A new cut faces the viewer through the camera's target: it removes the front half.
    auto towardsViewer = [this] {
        const halo::Camera& c = model_->scene().camera;
        return glm::normalize(c.rotation * glm::dvec3(0, 0, 1));
    };
    connect(add_, &QPushButton::clicked, this, [this, towardsViewer] {
        if (int(model_->scene().clipping.planes.size()) >= halo::kMaxClipPlanes) return;
        model_->edit(tr("Add cut"), [&](halo::Scene& s) {
            halo::ClipPlane p;
            p.point = s.camera.target;
            p.normal = towardsViewer();
            s.clipping.planes.push_back(p);
        });
        planes_->setCurrentRow(planes_->count() - 1);
    });
    connect(face_, &QPushButton::clicked, this, [this, towardsViewer] {
        const int i = currentPlane();
        if (i < 0) return;
        model_->edit(tr("Cut faces the viewer"), [&](halo::Scene& s) { s.clipping.planes[i].normal = towardsViewer(); });
    });
    connect(remove_, &QPushButton::clicked, this, [this] {
        const int i = currentPlane();
        if (i < 0) return;
        model_->edit(tr("Remove cut"), [&](halo::Scene& s) { s.clipping.planes.erase(s.clipping.planes.begin() + i); });
    });
    connect(offset_, &DragField::valueEdited, this, [this](double v) {
        const int i = currentPlane();
        if (i < 0) return;
        model_->edit(tr("Move cut"), [&](halo::Scene& s) {
            halo::ClipPlane& p = s.clipping.planes[i];
            // The point moves along the normal to the given signed distance from the origin.
            p.point += (v - glm::dot(p.point, p.normal)) * p.normal;
        }, kKeyRender);
    });
    connect(planes_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        const int i = planes_->row(item);
        const bool on = item->checkState() == Qt::Checked;
        if (i < 0 || i >= int(model_->scene().clipping.planes.size()) || model_->scene().clipping.planes[i].enabled == on) return;
        model_->edit(on ? tr("Cut on") : tr("Cut off"), [&](halo::Scene& s) { s.clipping.planes[i].enabled = on; });
    });
    connect(planes_, &QListWidget::currentRowChanged, this, &ClippingPanel::refresh);
    connect(model_, &SceneModel::sceneChanged, this, &ClippingPanel::refresh);
    refresh();
}

int ClippingPanel::currentPlane() const {
    const int i = planes_->currentRow();
    return i >= 0 && i < int(model_->scene().clipping.planes.size()) ? i : -1;
}

void ClippingPanel::refresh() {
    const halo::Clipping& c = model_->scene().clipping;
    for (int k = 0; k < 6; ++k) crop_[k]->setValue(k < 3 ? c.cropLo[k] : c.cropHi[k - 3]);
    {
        const QSignalBlocker block(planes_);
        const int keep = planes_->currentRow();
        planes_->clear();
        for (std::size_t i = 0; i < c.planes.size(); ++i) {
            const halo::ClipPlane& p = c.planes[i];
            auto* item = new QListWidgetItem(tr("Cut %1: normal (%2, %3, %4)").arg(i + 1).arg(p.normal.x, 0, 'f', 2)
                                                 .arg(p.normal.y, 0, 'f', 2).arg(p.normal.z, 0, 'f', 2), planes_);
            item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
            item->setCheckState(p.enabled ? Qt::Checked : Qt::Unchecked);
        }
        planes_->setCurrentRow(std::min(keep < 0 ? int(c.planes.size()) - 1 : keep, int(c.planes.size()) - 1));
    }
    {
        const QSignalBlocker block(cutFaceHalos_);
        cutFaceHalos_->setChecked(c.cutFaceHalos);
    }
    const int i = currentPlane();
    offset_->setEnabled(i >= 0);
    face_->setEnabled(i >= 0);
    remove_->setEnabled(i >= 0);
    add_->setEnabled(int(c.planes.size()) < halo::kMaxClipPlanes);
    if (i >= 0) offset_->setValue(glm::dot(c.planes[std::size_t(i)].point, c.planes[std::size_t(i)].normal));
}

} // namespace studio
