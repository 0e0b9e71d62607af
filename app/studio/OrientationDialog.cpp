#include "OrientationDialog.h"

#include <QDialogButtonBox>
#include <QGridLayout>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "halo/SceneSetup.h"
#include "halo/Volume.h"

namespace studio {

namespace {

constexpr halo::StandardView kViews[6] = {halo::StandardView::Anterior, halo::StandardView::Posterior,
                                          halo::StandardView::Left,     halo::StandardView::Right,
                                          halo::StandardView::Superior, halo::StandardView::Inferior};

// An export's premultiplied float image (bottom-up) as an opaque 8-bit picture (top-down).
QImage toPicture(const halo::Image& img) {
    QImage q(img.width, img.height, QImage::Format_RGBA8888_Premultiplied);
    for (int y = 0; y < img.height; ++y) {
        uchar* row = q.scanLine(img.height - 1 - y);
        const float* p = img.at(0, y);
        for (int i = 0; i < img.width * 4; ++i) row[i] = uchar(std::clamp(std::lround(double(p[i]) * 255.0), 0L, 255L));
    }
    return q;
}

// A framed square with a word, where a thumbnail is still rendering or could not be made.
QPixmap placeholder(const QString& text) {
    const int n = OrientationDialog::kThumbnailSize;
    QPixmap pm(n, n);
    pm.fill(QColor(60, 60, 60));
    QPainter p(&pm);
    p.setPen(QColor(200, 200, 200));
    p.drawRect(0, 0, n - 1, n - 1);
    p.drawText(QRect(4, 4, n - 8, n - 8), Qt::AlignCenter | Qt::TextWordWrap, text);
    return pm;
}

} // namespace

OrientationDialog::OrientationDialog(const halo::Scene& scene, std::shared_ptr<const halo::Volume> volume,
                                     RenderService* service, QWidget* parent)
    : QDialog(parent), scene_(scene), volume_(std::move(volume)), service_(service), stepLabel_(new QLabel(this)),
      message_(new QLabel(this)), ok_(nullptr) {
    setWindowTitle(tr("Set orientation"));
    auto* layout = new QVBoxLayout(this);
    QFont bold = stepLabel_->font();
    bold.setBold(true);
    stepLabel_->setFont(bold);
    layout->addWidget(stepLabel_);
    auto* grid = new QGridLayout;
    for (int i = 0; i < 6; ++i) {
        auto* b = new QToolButton(this);
        b->setObjectName(QString("view-%1").arg(halo::standardViewName(kViews[i])));
        b->setCheckable(true);
        b->setToolButtonStyle(Qt::ToolButtonTextUnderIcon);
        b->setIconSize(QSize(kThumbnailSize, kThumbnailSize));
        b->setIcon(QIcon(placeholder(tr("rendering…"))));
        // The names are those of the orientation shown now, which may be wrong: hence "now".
        b->setText(tr("now: %1").arg(halo::standardViewName(kViews[i])));
        connect(b, &QToolButton::clicked, this, [this, i] { pick(kViews[i]); });
        grid->addWidget(b, i / 3, i % 3);
        buttons_[std::size_t(i)] = b;
    }
    layout->addLayout(grid);
    message_->setWordWrap(true);
    message_->setMinimumHeight(message_->fontMetrics().lineSpacing() * 3);
    layout->addWidget(message_);
    auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    ok_ = box->button(QDialogButtonBox::Ok);
    QPushButton* again = box->addButton(tr("Start over"), QDialogButtonBox::ResetRole);
    connect(again, &QPushButton::clicked, this, &OrientationDialog::startOver);
    connect(box, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(box);
    connect(service_, &RenderService::frameReady, this, &OrientationDialog::thumbnailReady);
    showStep();
    requestNext();
}

QToolButton* OrientationDialog::viewButton(halo::StandardView v) const { return buttons_[std::size_t(int(v))]; }

QString OrientationDialog::message() const { return message_->text(); }

void OrientationDialog::requestNext() {
    if (next_ >= 6 || !volume_) return;
    if (!service_->ok()) {
        for (QToolButton* b : buttons_) b->setIcon(QIcon(placeholder(tr("no preview: %1").arg(service_->error()))));
        done_ = 6;
        next_ = 6;
        return;
    }
    // The standard view as the View menu sets it, framed the same way, without halos.
    halo::Scene s = scene_;
    s.halos.clear();
    s.width = s.height = 2 * kThumbnailSize;
    s.render.transparentBackground = false;
    const halo::Projection projection = s.camera.projection;
    s.camera.setStandardView(kViews[next_], volume_->extent(), halo::sceneAxes(s, *volume_));
    s.camera.projection = projection;
    halo::frameVisibleContent(s, *volume_);
    const halo::PreviewFrame p = halo::previewFrame(s, s.width, s.height, 2);
    pending_ = service_->requestExport(p.scene, p.width, p.height);
}

void OrientationDialog::thumbnailReady(const FrameResultPtr& r) {
    if (r->id != pending_ || next_ >= 6) return;
    QToolButton* b = buttons_[std::size_t(next_)];
    if (!r->error.isEmpty()) b->setIcon(QIcon(placeholder(tr("could not render: %1").arg(r->error))));
    else if (r->cancelled) b->setIcon(QIcon(placeholder(tr("cancelled"))));
    else b->setIcon(QIcon(QPixmap::fromImage(toPicture(r->image))));
    ++done_;
    ++next_;
    requestNext();
}

void OrientationDialog::pick(halo::StandardView v) {
    if (step_ == 0) {
        front_ = v;
        step_ = 1;
    } else if (step_ == 1) {
        const auto code = halo::orientationFromViews(halo::sceneAxes(scene_, *volume_), front_, v);
        if (!code) {
            showStep();
            message_->setText(tr("<span style='color:#c03020'>The top of the head is not seen from the face's side "
                                 "or from the opposite one: click one of the four views at a right angle to the "
                                 "face's view.</span>"));
            return;
        }
        code_ = code;
        step_ = 2;
    }
    showStep();
}

void OrientationDialog::startOver() {
    step_ = 0;
    code_.reset();
    showStep();
}

void OrientationDialog::showStep() {
    for (int i = 0; i < 6; ++i) {
        const bool picked = step_ >= 1 && kViews[i] == front_;
        buttons_[std::size_t(i)]->setChecked(picked);
        buttons_[std::size_t(i)]->setEnabled(step_ < 2 && !picked);
    }
    ok_->setEnabled(step_ == 2);
    if (step_ == 0) {
        stepLabel_->setText(tr("Step 1 of 2: Click the view that shows the face (the front)"));
        message_->setText(tr("The views as the volume is shown now; their names may be wrong."));
    } else if (step_ == 1) {
        stepLabel_->setText(tr("Step 2 of 2: Click the view that shows the top of the head"));
        message_->setText(tr("The face: the view shown now as %1.").arg(halo::standardViewName(front_)));
    } else {
        stepLabel_->setText(tr("Orientation %1").arg(QString::fromStdString(*code_)));
        message_->setText(tr("With %1 the anterior view shows the face, the top of the head up. Left and right "
                             "cannot be told apart from outside: they are kept as shown now; if they are swapped, use "
                             "View ▸ Orientation ▸ Flip left–right afterwards.")
                              .arg(QString::fromStdString(*code_)));
    }
}

} // namespace studio
