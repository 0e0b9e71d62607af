#include "FocusOverlay.h"

#include <QPainter>

#include "SceneModel.h"
#include "halo/Picking.h"

namespace studio {

FocusOverlay::FocusOverlay(SceneModel* model, QWidget* parent) : QWidget(parent), model_(model) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    connect(model_, &SceneModel::sceneChanged, this, qOverload<>(&QWidget::update));
    connect(model_, &SceneModel::currentHaloChanged, this, qOverload<>(&QWidget::update));
}

void FocusOverlay::paintEvent(QPaintEvent*) {
    const halo::HaloParams* h = model_->currentHaloParams();
    if (!h || !h->focus.enabled || !model_->volume() || width() < 2 || height() < 2) return;
    const halo::Scene& s = model_->scene();
    const halo::Volume& v = *model_->volume();
    const glm::dvec3 right = s.camera.rotation * glm::dvec3(1, 0, 0);
    auto project = [&](glm::dvec3 w) {
        const glm::dvec3 q = halo::projectToView(s, v, w, width(), height());
        return QPointF(q.x, height() - q.y);
    };
    const QPointF c = project(h->focus.point);
    const double r = std::hypot(project(h->focus.point + right * h->focus.radius).x() - c.x(),
                                project(h->focus.point + right * h->focus.radius).y() - c.y());
    const glm::dvec3 outer = h->focus.point + right * (h->focus.radius + h->focus.transition);
    const double ro = std::hypot(project(outer).x() - c.x(), project(outer).y() - c.y());
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    for (const QColor& col : {QColor(0, 0, 0, 160), QColor(255, 200, 60, 230)}) {
        const double w = col.alpha() == 160 ? 3.0 : 1.5;
        p.setPen(QPen(col, w));
        p.drawEllipse(c, r, r);
        p.setPen(QPen(col, w, Qt::DashLine));
        p.drawEllipse(c, ro, ro);
        p.setPen(QPen(col, w));
        p.drawLine(c - QPointF(6, 0), c + QPointF(6, 0));
        p.drawLine(c - QPointF(0, 6), c + QPointF(0, 6));
    }
}

} // namespace studio
