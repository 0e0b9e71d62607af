#include "HaloView.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>

#include <glm/gtc/quaternion.hpp>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "ExportFrame.h"
#include "FocusOverlay.h"
#include "PanelUtil.h"
#include "RenderService.h"
#include "SceneModel.h"
#include "halo/SceneSetup.h"
#include "halo/Error.h"
#include "halo/CutHandles.h"
#include "halo/Picking.h"
#include "halo/Scene.h"
#include "halo/TransferFunctionIO.h"

namespace studio {

namespace {
constexpr int kIdleMs = 250;          // quiet time before the full frame
constexpr double kOrbitDegPerPx = 0.4;

QString formatMs(double ms) {
    return ms < 1000 ? QString("%1 ms").arg(ms, 0, 'f', 0) : QString("%1 s").arg(ms / 1000.0, 0, 'f', 2);
}
} // namespace

HaloView::HaloView(SceneModel* model, QWidget* parent)
    : QOpenGLWidget(parent), model_(model), service_(new RenderService(this)), overlay_(new FocusOverlay(model, this)) {
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(64, 64);
    idle_.setSingleShot(true);
    idle_.setInterval(kIdleMs);
    connect(&idle_, &QTimer::timeout, this, &HaloView::refine);
    wheelEnd_.setSingleShot(true);
    wheelEnd_.setInterval(400);
    connect(&wheelEnd_, &QTimer::timeout, this, [this] {
        if (wheeling_) model_->endInteraction();
        wheeling_ = false;
    });
    connect(model_, &SceneModel::sceneChanged, this, &HaloView::sceneChanged);
    connect(model_, &SceneModel::volumeChanged, this, [this] {
        syncVolume();
        sceneChanged();
    });
    connect(model_, &SceneModel::labelsChanged, this, [this] {
        syncVolume();
        sceneChanged();
    });
    connect(model_, &SceneModel::interactionChanged, this, [this](bool on) {
        if (on) service_->cancelViewFrames();
        else idle_.start();
    });
    connect(service_, &RenderService::frameReady, this, &HaloView::frameReady);
    connect(service_, &RenderService::progress, this, [this](quint64 id, FrameKind kind, double f) {
        if (kind == FrameKind::Full && id == fullId_) emit refineProgress(f);
    });
    if (!service_->ok())
        QTimer::singleShot(0, this, [this] {
            emit errorOccurred(tr("OpenGL"), tr("The view cannot render: %1").arg(service_->error()));
        });
}

HaloView::~HaloView() = default;

bool HaloView::ready() const { return service_->ok(); }
QString HaloView::contextError() const { return service_->error(); }
bool HaloView::busy() const { return service_->refining(); }
int HaloView::maxTextureSize() const { return service_->maxTextureSize(); }

void HaloView::setTool(Tool t) {
    if (t == tool_) return;
    tool_ = t;
    setCursor(t == Tool::Focus ? Qt::CrossCursor : t == Tool::Cut ? Qt::SizeAllCursor : Qt::ArrowCursor);
    if (t == Tool::Focus) emit statusMessage(tr("Click a structure to place the focus; drag for its radius. Esc returns to navigation."));
    if (t == Tool::Cut)
        emit statusMessage(tr("Drag a square to move a crop box face, a round handle to move a cut; elsewhere a drag "
                              "orbits. Esc returns to navigation."));
    update();
    emit toolChanged(t);
}

void HaloView::setPreviewDivisor(int d) {
    divisor_ = std::clamp(d, 1, 16);
    sceneChanged();
}

void HaloView::cancelRefine() {
    // Stays a preview until the next edit.
    needRefine_ = false;
    idle_.stop();
    service_->cancelViewFrames();
    emit refineProgress(-1);
}

double HaloView::aspect() const { return double(std::max(1, width())) / double(std::max(1, height())); }

QSize HaloView::fullSize() const {
    const double dpr = devicePixelRatioF();
    return {std::max(1, int(std::lround(width() * dpr))), std::max(1, int(std::lround(height() * dpr)))};
}

halo::Scene HaloView::viewScene() const {
    halo::Scene s = model_->scene();
    s.render.transparentBackground = false;  // the view shows the background colour
    return s;
}

void HaloView::syncVolume() {
    if (!ready() || !model_->volume()) return;
    QString err;
    if (service_->volume() != model_->volume().get() && !uploadVolume(model_->volume(), &err))
        emit errorOccurred(tr("Volume"), err);
    // The label map follows the volume (a new grid drops it on the renderer).
    const auto& labels = model_->labels();
    if (service_->volume() == model_->volume().get() && service_->labels() != labels.get() &&
        !service_->setLabels(labels, &err))
        emit errorOccurred(tr("Labels"), err);
}

bool HaloView::canUpload(const std::shared_ptr<const halo::Volume>& v) const {
    if (!v) return true;
    // A volume past the texture size on one axis is held as several textures along it
    // (VolumeTextures.h); past it on two it is not.
    const glm::ivec3 d = v->dims();
    const int m = maxTextureSize() - 2;  // the gradients' ghost voxels
    return int(d.x > m) + int(d.y > m) + int(d.z > m) <= 1;
}

bool HaloView::uploadVolume(std::shared_ptr<const halo::Volume> v, QString* error) {
    if (!v) return true;
    if (!service_->setVolume(std::move(v), error)) return false;
    needRefine_ = true;
    ++revision_;
    return true;
}

void HaloView::sceneChanged() {
    ++revision_;
    needRefine_ = true;
    requestPreview();
    if (!model_->interacting()) idle_.start();
}

void HaloView::resizeEvent(QResizeEvent* e) {
    QOpenGLWidget::resizeEvent(e);
    overlay_->setGeometry(rect());
    sceneChanged();
}

void HaloView::requestPreview() {
    if (!ready() || !model_->volume() || !service_->volume()) return;
    if (previewInFlight_) {  // one at a time: the next one shows the newest scene
        previewWanted_ = true;
        return;
    }
    const QSize full = fullSize();
    const halo::PreviewFrame p = halo::previewFrame(viewScene(), full.width(), full.height(), divisor_);
    previewInFlight_ = true;
    previewWanted_ = false;
    service_->requestFrame(p.scene, p.width, p.height, FrameKind::Preview, revision_);
}

void HaloView::refine() {
    if (!ready() || !needRefine_ || !model_->volume() || !service_->volume() || !isVisible()) return;
    if (model_->interacting()) return;  // interactionChanged(false) restarts the timer
    if (previewInFlight_) {  // after the preview: a full frame would abandon nothing, but wait
        idle_.start();
        return;
    }
    const QSize size = fullSize();
    fullId_ = service_->requestFrame(viewScene(), size.width(), size.height(), FrameKind::Full, revision_);
    emit refineProgress(0);
}

void HaloView::frameReady(const std::shared_ptr<const FrameResult>& r) {
    if (r->kind == FrameKind::Export) return;
    if (r->kind == FrameKind::Preview) previewInFlight_ = false;
    if (r->kind == FrameKind::Full && r->id == fullId_) emit refineProgress(-1);
    if (!r->error.isEmpty()) {
        needRefine_ = false;
        emit errorOccurred(tr("Rendering"), r->error);
    } else if (!r->cancelled && !r->display.isNull() && r->revision >= shownRevision_) {
        // A full frame of the current scene is never replaced by an older preview, and during an
        // export not by any preview: the full frame follows the export.
        const bool keepFull = lastRefined_ && (r->revision == shownRevision_ || service_->exporting());
        if (!(r->kind == FrameKind::Preview && keepFull)) {
            last_ = r->display;
            shownRevision_ = r->revision;
            lastRefined_ = r->kind == FrameKind::Full;
            if (lastRefined_ && r->revision == revision_) needRefine_ = false;
            emit frameInfo(lastRefined_ ? tr("%1×%2 · %3 · %4 halo(s)")
                                              .arg(r->width).arg(r->height).arg(formatMs(r->stats.milliseconds))
                                              .arg(model_->scene().activeHaloCount())
                                        : tr("preview %1×%2 · %3").arg(r->width).arg(r->height).arg(formatMs(r->stats.milliseconds)));
            update();
            if (refined()) QTimer::singleShot(0, this, &HaloView::refinedFrameShown);
        }
    }
    if (previewWanted_) requestPreview();
    if (r->kind == FrameKind::Full && r->cancelled && needRefine_ && !model_->interacting()) idle_.start();
}

void HaloView::paintGL() {
    QPainter p(this);
    const glm::dvec4 bg = model_->scene().render.background;
    p.fillRect(rect(), QColor::fromRgbF(float(bg.r), float(bg.g), float(bg.b)));
    if (last_.isNull()) return;
    // The last finished frame, scaled to the view (a preview is smaller): never a blank view.
    p.setRenderHint(QPainter::SmoothPixmapTransform, last_.size() != fullSize());
    p.drawImage(QRectF(rect()), last_);
    if (marker_) drawOrientationMarker(p);
    if (tool_ == Tool::Cut) drawCutHandles(p);
    if (!exportFrame_.isEmpty()) drawExportFrame(p, QSizeF(size()), exportFrame_);
}

void HaloView::setExportFrame(QSize figure) {
    exportFrame_ = figure;
    update();
}

// The crop box's edges, a square on each face's centre and a disc on each cut, in the view's
// pixels (halo::cutHandles works bottom-up).
void HaloView::drawCutHandles(QPainter& p) const {
    const auto& v = model_->volume();
    if (!v) return;
    const halo::Scene& s = model_->scene();
    auto toWidget = [this](glm::dvec2 q) { return QPointF(q.x, height() - q.y); };
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setPen(QPen(QColor(255, 200, 40, 200), 1.2, Qt::DashLine));
    for (const auto& [a, b] : halo::cropBoxEdges(s, *v, width(), height())) p.drawLine(toWidget(a), toWidget(b));
    const auto handles = halo::cutHandles(s, *v, width(), height());
    for (std::size_t i = 0; i < handles.size(); ++i) {
        const QPointF c = toWidget(handles[i].screen);
        const bool active = int(i) == cutHandle_;
        p.setPen(QPen(QColor(40, 30, 0), 1.2));
        p.setBrush(active ? QColor(255, 255, 255) : QColor(255, 200, 40));
        if (handles[i].kind == halo::CutHandle::Kind::CropFace) p.drawRect(QRectF(c - QPointF(5, 5), QSizeF(10, 10)));
        else p.drawEllipse(c, 6.5, 6.5);
    }
}

int HaloView::cutHandleAt(QPointF pos) const {
    const auto& v = model_->volume();
    if (!v) return -1;
    const auto handles = halo::cutHandles(model_->scene(), *v, width(), height());
    return halo::nearestCutHandle(handles, {pos.x(), height() - pos.y()}, 12.0);
}

void HaloView::setOrientationMarker(bool on) {
    marker_ = on;
    update();
}

bool HaloView::markerShowsPatientLetters() const {
    const auto& v = model_->volume();
    return v && halo::sceneOrientationKnown(model_->scene(), *v);
}

// The patient axes as the camera sees them: a line towards L, P and S each, labelled, in the
// lower left corner; an axis pointing away from the viewer is drawn thinner. When the
// orientation is a guess the letters would look as certain as a DICOM series': the lines stay
// (they still show how the view turns), the letters give way to one "?".
void HaloView::drawOrientationMarker(QPainter& p) const {
    const bool letters = markerShowsPatientLetters();
    const glm::dquat toCam = glm::inverse(model_->scene().camera.rotation);
    const QPointF c(34, height() - 34);
    const double len = 22;
    const glm::dvec4 bg = model_->scene().render.background;
    const bool dark = 0.299 * bg.r + 0.587 * bg.g + 0.114 * bg.b < 0.5;
    const QColor ink = dark ? QColor(230, 230, 230) : QColor(40, 40, 40);
    const char* pos[3] = {"L", "P", "S"};
    const char* neg[3] = {"R", "A", "I"};
    p.setRenderHint(QPainter::Antialiasing, true);
    QFont f = p.font();
    f.setPixelSize(11);
    f.setBold(true);
    p.setFont(f);
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 w(0);
        w[a] = 1;
        const glm::dvec3 d = toCam * w;
        // The end that points towards the viewer (or the positive one when in the image plane).
        const bool flipEnd = d.z < -1e-6;
        const glm::dvec3 e = flipEnd ? -d : d;
        const QPointF tip = c + QPointF(e.x, -e.y) * len;
        p.setPen(QPen(ink, 1.6));
        p.drawLine(c, tip);
        const QPointF label = c + QPointF(e.x, -e.y) * (len + 8) - QPointF(4, -4);
        if (letters) p.drawText(label, QString::fromLatin1(flipEnd ? neg[a] : pos[a]));
    }
    if (!letters) p.drawText(c + QPointF(len + 6, -len - 2), QStringLiteral("?"));
}

double HaloView::mmPerPixel(double depth) const {
    const halo::Camera& c = model_->scene().camera;
    const double h = std::max(1, std::min(width(), height()));  // the camera spans the shorter side
    if (c.projection == halo::Projection::Orthographic) return c.orthoHeight / h;
    return 2.0 * std::max(depth, 1e-3) * std::tan(c.fovYDeg * 0.5 * 3.14159265358979 / 180.0) / h;
}

bool HaloView::placeFocusAt(QPointF pos) {
    const auto& v = model_->volume();
    if (!v || !model_->currentHaloParams()) {
        emit statusMessage(tr("Add a halo first: the focus belongs to a halo"));
        return false;
    }
    const auto hit = halo::pickFirstHit(*v, model_->scene(), pos.x(), height() - pos.y(), width(), height());
    if (!hit) {
        emit statusMessage(tr("No visible structure under the cursor"));
        return false;
    }
    const glm::dvec3 p = *hit;
    model_->editCurrentHalo(tr("Place focus"), [&](halo::HaloParams& h) {
        h.focus.point = p;
        h.focus.enabled = true;
    }, kKeyFocus);
    focusDepth_ = halo::projectToView(model_->scene(), *v, p, width(), height()).z;
    QString where;
    if (const halo::LabelMap* labels = model_->activeLabels()) {
        // The label at the picked point: world -> texture coordinates of the box.
        const glm::dvec3 t = glm::inverse(halo::sceneAxes(model_->scene(), *v)) * p / v->extent() + 0.5;
        const int l = labels->atTexture(t);
        if (l > 0) where = tr(" in %1 (label %2)").arg(QString::fromStdString(labels->entries[std::size_t(l)].name))
                               .arg(labels->entries[std::size_t(l)].value);
    }
    emit statusMessage(tr("Focus at (%1, %2, %3) mm%4").arg(p.x, 0, 'f', 1).arg(p.y, 0, 'f', 1).arg(p.z, 0, 'f', 1).arg(where));
    return true;
}

void HaloView::mousePressEvent(QMouseEvent* e) {
    pressPos_ = lastPos_ = e->position();
    const bool focus = e->button() == Qt::LeftButton &&
                       (tool_ == Tool::Focus || (e->modifiers() & Qt::ControlModifier));
    model_->beginInteraction();
    cutHandle_ = tool_ == Tool::Cut && e->button() == Qt::LeftButton ? cutHandleAt(e->position()) : -1;
    // Ctrl+right-drag: window/level on the transfer function (horizontal level, vertical width),
    // one undo step. (Ctrl+left places the focus, Shift then sets its transition.)
    const bool windowLevel = e->button() == Qt::RightButton && (e->modifiers() & Qt::ControlModifier);
    if (windowLevel) {
        drag_ = Drag::WindowLevel;
        windowLevelStart_ = model_->scene().transferFunction;
    } else if (focus) {
        drag_ = placeFocusAt(e->position()) ? Drag::FocusRadius : Drag::None;
    } else if (cutHandle_ >= 0) {
        drag_ = Drag::Cut;
        update();
    } else if (e->button() == Qt::LeftButton && !(e->modifiers() & Qt::ShiftModifier)) {
        drag_ = Drag::Orbit;
    } else {
        drag_ = Drag::Pan;
    }
    if (drag_ == Drag::None) model_->endInteraction();
}

void HaloView::mouseMoveEvent(QMouseEvent* e) {
    const QPointF d = e->position() - lastPos_;
    lastPos_ = e->position();
    switch (drag_) {
    case Drag::Orbit:
        model_->edit(tr("Orbit"), [&](halo::Scene& s) { s.camera.orbit(d.x() * kOrbitDegPerPx, d.y() * kOrbitDegPerPx); },
                     kKeyCamera);
        break;
    case Drag::Pan: {
        const double mm = mmPerPixel(model_->scene().camera.distance);
        model_->edit(tr("Pan"), [&](halo::Scene& s) { s.camera.pan(d.x() * mm, -d.y() * mm); }, kKeyCamera);
        break;
    }
    case Drag::FocusRadius:
    case Drag::FocusTransition: {
        const QPointF r = e->position() - pressPos_;
        const double mm = std::hypot(r.x(), r.y()) * mmPerPixel(focusDepth_);
        if (std::hypot(r.x(), r.y()) < 4) break;
        const bool transition = e->modifiers() & Qt::ShiftModifier;
        model_->editCurrentHalo(transition ? tr("Focus transition") : tr("Focus radius"), [&](halo::HaloParams& h) {
            if (transition) h.focus.transition = std::max(0.0, mm - h.focus.radius);
            else h.focus.radius = mm;
        }, kKeyFocus);
        break;
    }
    case Drag::Cut: {
        const auto& v = model_->volume();
        if (!v) break;
        // The handle again from the scene as it is now: the face or cut has moved.
        const auto handles = halo::cutHandles(model_->scene(), *v, width(), height());
        if (cutHandle_ < 0 || cutHandle_ >= int(handles.size())) break;
        const halo::CutHandle h = handles[std::size_t(cutHandle_)];
        model_->edit(h.kind == halo::CutHandle::Kind::CropFace ? tr("Move crop face") : tr("Move cut"),
                     [&](halo::Scene& s) { halo::dragCutHandle(s, *v, h, {d.x(), -d.y()}); }, kKeyClipping);
        break;
    }
    case Drag::WindowLevel: {
        const QPointF t = e->position() - pressPos_;
        const auto [level, width] = windowLevelOf(t.x(), t.y());
        model_->edit(tr("Window/level"), [&](halo::Scene& s) { s.transferFunction = halo::windowLevel(windowLevelStart_, level, width); },
                     kKeyTransferFunction);
        break;
    }
    case Drag::None:
        break;
    }
}

std::pair<double, double> HaloView::windowLevelOf(double dx, double dy) const {
    // Across the whole view: the level over half the value range; up 200 pixels: half the width.
    return {0.5 * dx / std::max(1, width()), std::pow(2.0, dy / 200.0)};
}

void HaloView::mouseReleaseEvent(QMouseEvent*) {
    if (drag_ == Drag::None) return;
    const bool placedFocus = drag_ == Drag::FocusRadius || drag_ == Drag::FocusTransition;
    if (drag_ == Drag::Cut) {
        cutHandle_ = -1;
        update();
    }
    drag_ = Drag::None;
    model_->endInteraction();
    // The focus is placed: the next drag orbits again (F or the Focus dock picks again).
    if (placedFocus && tool_ == Tool::Focus) {
        setTool(Tool::Navigate);
        emit statusMessage(tr("Focus placed. Press F to place it again."));
    }
}

void HaloView::wheelEvent(QWheelEvent* e) {
    const double steps = e->angleDelta().y() / 120.0;
    if (steps == 0) return;
    if (!wheeling_) {
        wheeling_ = true;
        model_->beginInteraction();
    }
    wheelEnd_.start();
    model_->edit(tr("Zoom"), [&](halo::Scene& s) { s.camera.zoom(std::pow(1.15, steps)); }, kKeyCamera);
    e->accept();
}

void HaloView::keyPressEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Escape) {
        cancelRefine();
        setTool(Tool::Navigate);
    } else {
        QOpenGLWidget::keyPressEvent(e);
    }
}

} // namespace studio
