#include "HaloView.h"

#include <QCoreApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "FocusOverlay.h"
#include "PanelUtil.h"
#include "SceneModel.h"
#include "halo/Error.h"
#include "halo/Picking.h"
#include "halo/Renderer.h"
#include "halo/Scene.h"

namespace studio {

namespace {
constexpr int kIdleMs = 250;          // quiet time before the full frame
constexpr double kOrbitDegPerPx = 0.4;
constexpr double kPreviewSampleDistance = 2.0;

// The renderer checks glGetError after a frame; errors left by Qt's own drawing in this context
// must not be blamed on it.
void drainGlErrors(QOpenGLContext* c, const char* where) {
    QOpenGLFunctions* f = c->functions();
    for (int i = 0; i < 16; ++i) {
        const GLenum e = f->glGetError();
        if (e == GL_NO_ERROR) break;
        qWarning("halo-studio: stale OpenGL error 0x%x before %s", unsigned(e), where);
    }
}

} // namespace

// The renderer restores the framebuffer bound when a frame starts. Qt may replace the widget's
// framebuffer while events are processed mid-frame (progress), and restoring a deleted name is an
// error; so frames start from framebuffer 0, and makeCurrent() binds the widget's again.
void HaloView::unbindWidgetFramebuffer() {
    context()->functions()->glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

namespace {

QString formatMs(double ms) {
    return ms < 1000 ? QString("%1 ms").arg(ms, 0, 'f', 0) : QString("%1 s").arg(ms / 1000.0, 0, 'f', 2);
}
} // namespace

HaloView::HaloView(SceneModel* model, QWidget* parent)
    : QOpenGLWidget(parent), model_(model), overlay_(new FocusOverlay(model, this)) {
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
    connect(model_, &SceneModel::interactionChanged, this, [this](bool on) {
        if (on) abandonFrame();
        else idle_.start();
    });
}

HaloView::~HaloView() {
    if (renderer_) {
        makeCurrent();
        previewFbo_.reset();
        renderer_.reset();
        doneCurrent();
    }
}

void HaloView::setTool(Tool t) {
    if (t == tool_) return;
    tool_ = t;
    setCursor(t == Tool::Focus ? Qt::CrossCursor : Qt::ArrowCursor);
    emit toolChanged(t);
}

void HaloView::setPreviewDivisor(int d) {
    divisor_ = std::clamp(d, 1, 16);
    sceneChanged();
}

void HaloView::runWhenIdle(std::function<void()> f) {
    if (!rendering_) {
        f();
        return;
    }
    whenIdle_.push_back(std::move(f));
    abandonFrame();
}

void HaloView::abandonFrame() {
    if (rendering_) cancel_ = true;
}

void HaloView::cancelRefine() {
    // Stays a preview until the next edit.
    needRefine_ = false;
    abandonFrame();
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

void HaloView::initializeGL() {
    try {
        renderer_ = std::make_unique<halo::Renderer>([](const char* name) {
            return reinterpret_cast<halo::GLProc>(QOpenGLContext::currentContext()->getProcAddress(name));
        });
    } catch (const halo::Error& e) {
        contextError_ = QString::fromStdString(e.what());
        renderer_.reset();
        QTimer::singleShot(0, this, [this] {
            emit errorOccurred(tr("OpenGL"), tr("The view cannot render: %1").arg(contextError_));
        });
        return;
    }
    maxTexture_ = renderer_->max3DTextureSize();
    syncVolume();
    idle_.start();
}

void HaloView::syncVolume() {
    if (!renderer_ || !model_->volume() || renderer_->volume() == model_->volume().get()) return;
    QString err;
    if (!uploadVolume(model_->volume(), &err)) emit errorOccurred(tr("Volume"), err);
}

bool HaloView::canUpload(const std::shared_ptr<const halo::Volume>& v) const {
    if (!v) return true;
    const glm::ivec3 d = v->dims();
    return d.x <= maxTexture_ && d.y <= maxTexture_ && d.z <= maxTexture_;
}

bool HaloView::uploadVolume(std::shared_ptr<const halo::Volume> v, QString* error) {
    if (!renderer_ || !v) return true;  // uploaded by initializeGL / syncVolume later
    if (renderer_->volume() == v.get()) return true;
    makeCurrent();
    try {
        renderer_->setVolume(std::move(v));
    } catch (const halo::Error& e) {
        if (error) *error = QString::fromStdString(e.what());
        doneCurrent();
        return false;
    }
    doneCurrent();
    frameDirty_ = needRefine_ = true;
    return true;
}

void HaloView::sceneChanged() {
    frameDirty_ = true;
    needRefine_ = true;
    announced_ = false;
    if (rendering_) {
        abandonFrame();  // the frame in progress is out of date
        return;
    }
    update();
    if (!model_->interacting()) idle_.start();
}

void HaloView::resizeGL(int, int) {
    frameDirty_ = needRefine_ = true;
    announced_ = false;
    idle_.start();
}

void HaloView::resizeEvent(QResizeEvent* e) {
    QOpenGLWidget::resizeEvent(e);
    overlay_->setGeometry(rect());
}

void HaloView::renderPreview() {
    const QSize full = fullSize();
    const QSize size(std::max(16, full.width() / divisor_), std::max(16, full.height() / divisor_));
    halo::Scene s = viewScene();
    s.render.sampleDistance = std::max(s.render.sampleDistance, kPreviewSampleDistance);
    // Halos reach about 2^N pixels: fewer passes keep their width in the scaled-up preview.
    const int fewer = int(std::lround(std::log2(double(divisor_))));
    s.haloSettings.spreadingPasses = std::max(0, s.haloSettings.spreadingPasses - fewer);
    drainGlErrors(context(), "a preview");
    unbindWidgetFramebuffer();
    try {
        const halo::FrameStats st = renderer_->render(s, size.width(), size.height());
        lastSize_ = size;
        lastRefined_ = false;
        frameDirty_ = false;
        emit frameInfo(tr("preview %1×%2 · %3").arg(size.width()).arg(size.height()).arg(formatMs(st.milliseconds)));
    } catch (const halo::Error& e) {
        lastSize_ = QSize();
        frameDirty_ = false;
        needRefine_ = false;
        emit errorOccurred(tr("Rendering"), QString::fromStdString(e.what()));
    }
}

void HaloView::refine() {
    if (!renderer_ || rendering_ || !needRefine_ || !model_->volume() || !isVisible()) return;
    if (model_->interacting()) return;  // interactionChanged(false) restarts the timer
    makeCurrent();
    rendering_ = true;
    cancel_ = clobbered_ = false;
    frameDirty_ = false;
    const QSize size = fullSize();
    const halo::Scene s = viewScene();
    halo::RenderOptions opt;
    opt.progress = [this](double f) {
        emit refineProgress(f);
        QCoreApplication::processEvents();
        makeCurrent();  // compositing the window may have made another context current
        return !(cancel_ || clobbered_ || frameDirty_ || model_->interacting());
    };
    bool ok = false;
    drainGlErrors(context(), "a frame");
    unbindWidgetFramebuffer();
    try {
        const halo::FrameStats st = renderer_->render(s, size.width(), size.height(), opt);
        lastSize_ = size;
        lastRefined_ = true;
        needRefine_ = false;
        ok = true;
        emit frameInfo(tr("%1×%2 · %3 · %4 halo(s)")
                           .arg(size.width()).arg(size.height()).arg(formatMs(st.milliseconds))
                           .arg(s.activeHaloCount()));
    } catch (const halo::Cancelled&) {
        // The renderer's targets hold a partial frame now; a preview replaces it.
        frameDirty_ = true;
    } catch (const halo::Error& e) {
        frameDirty_ = true;
        needRefine_ = false;
        emit errorOccurred(tr("Rendering"), QString::fromStdString(e.what()));
    }
    rendering_ = false;
    doneCurrent();
    emit refineProgress(-1);
    if (!ok && needRefine_ && !model_->interacting()) idle_.start();
    auto pending = std::move(whenIdle_);
    whenIdle_.clear();
    for (auto& f : pending) f();
    update();
}

halo::Image HaloView::renderImage(const halo::Scene& s, int w, int h, const std::function<bool(double)>& progress) {
    if (!renderer_) throw halo::ContextError(contextError_.isEmpty() ? "no OpenGL context yet" : contextError_.toStdString());
    if (rendering_) throw halo::RenderError("the view is busy rendering");
    makeCurrent();
    rendering_ = true;
    halo::Image img;
    try {
        halo::RenderOptions opt;
        opt.progress = [&](double f) {
            const bool go = !progress || progress(f);
            makeCurrent();
            return go;
        };
        drainGlErrors(context(), "a figure");
        unbindWidgetFramebuffer();
        renderer_->render(s, w, h, opt);
        img = renderer_->readImage();
    } catch (...) {
        rendering_ = false;
        frameDirty_ = needRefine_ = true;
        doneCurrent();
        update();
        throw;
    }
    rendering_ = false;
    // The renderer's last frame is the figure now; the view renders its own again.
    frameDirty_ = needRefine_ = true;
    announced_ = false;
    doneCurrent();
    update();
    idle_.start();
    return img;
}

void HaloView::paintGL() {
    if (rendering_) {
        clobbered_ = true;  // Qt reset our viewport and framebuffer: the frame restarts later
        return;
    }
    QOpenGLExtraFunctions* f = context()->extraFunctions();
    const glm::dvec4 bg = model_->scene().render.background;
    f->glClearColor(float(bg.r), float(bg.g), float(bg.b), 1.0f);
    f->glClear(GL_COLOR_BUFFER_BIT);
    if (!renderer_ || !model_->volume() || !renderer_->volume()) return;
    if (frameDirty_) renderPreview();
    drawLastFrame();
    if (lastRefined_ && !frameDirty_ && !announced_) {
        announced_ = true;
        QTimer::singleShot(0, this, &HaloView::refinedFrameShown);
    }
}

void HaloView::drawLastFrame() {
    if (!lastSize_.isValid()) return;
    const QSize full = fullSize();
    const GLuint target = defaultFramebufferObject();
    if (lastSize_ == full) {
        renderer_->drawTo(target, 0, 0, full.width(), full.height());
        return;
    }
    // The renderer draws 1:1; scale a preview up with a linear blit.
    if (!previewFbo_ || previewFbo_->size() != lastSize_)
        previewFbo_ = std::make_unique<QOpenGLFramebufferObject>(lastSize_);
    renderer_->drawTo(previewFbo_->handle(), 0, 0, lastSize_.width(), lastSize_.height());
    QOpenGLExtraFunctions* f = context()->extraFunctions();
    f->glBindFramebuffer(GL_READ_FRAMEBUFFER, previewFbo_->handle());
    f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    f->glBlitFramebuffer(0, 0, lastSize_.width(), lastSize_.height(), 0, 0, full.width(), full.height(),
                         GL_COLOR_BUFFER_BIT, GL_LINEAR);
    f->glBindFramebuffer(GL_FRAMEBUFFER, target);
}

double HaloView::mmPerPixel(double depth) const {
    const halo::Camera& c = model_->scene().camera;
    const double h = std::max(1, height());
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
    emit statusMessage(tr("Focus at (%1, %2, %3) mm").arg(p.x, 0, 'f', 1).arg(p.y, 0, 'f', 1).arg(p.z, 0, 'f', 1));
    return true;
}

void HaloView::mousePressEvent(QMouseEvent* e) {
    pressPos_ = lastPos_ = e->position();
    const bool focus = e->button() == Qt::LeftButton &&
                       (tool_ == Tool::Focus || (e->modifiers() & Qt::ControlModifier));
    model_->beginInteraction();
    if (focus) {
        drag_ = placeFocusAt(e->position()) ? Drag::FocusRadius : Drag::None;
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
    case Drag::None:
        break;
    }
}

void HaloView::mouseReleaseEvent(QMouseEvent*) {
    if (drag_ == Drag::None) return;
    drag_ = Drag::None;
    model_->endInteraction();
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
