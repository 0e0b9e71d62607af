#include "RenderService.h"

#include "halo/Annotations.h"
#include "halo/Callouts.h"

#include <QMetaObject>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "halo/Context.h"
#include "halo/Error.h"
#include "halo/TiledRender.h"
#include "halo/TurntableRender.h"
#include "halo/WarmPrograms.h"
#include "halo/Volume.h"

namespace studio {

namespace {

// Premultiplied float, bottom-up -> 8-bit premultiplied, top-down.
QImage toDisplay(const halo::Image& img) {
    QImage q(img.width, img.height, QImage::Format_RGBA8888_Premultiplied);
    for (int y = 0; y < img.height; ++y) {
        uchar* row = q.scanLine(img.height - 1 - y);
        const float* p = img.at(0, y);
        for (int i = 0; i < img.width * 4; ++i)
            row[i] = uchar(std::clamp(std::lround(double(p[i]) * 255.0), 0L, 255L));
    }
    return q;
}

// EGL first (the GPU where there is one), OSMesa otherwise; HALO_STUDIO_GL=egl|osmesa forces one.
std::unique_ptr<halo::GLContext> makeContext() {
    const char* forced = std::getenv("HALO_STUDIO_GL");
    halo::ContextKind kind;
    if (forced && *forced) {
        if (!halo::parseContextKind(forced, kind))
            throw halo::ContextError(std::string("HALO_STUDIO_GL: osmesa or egl (got '") + forced + "')");
        return halo::createHeadlessContext(kind);
    }
    std::string eglError;
    if (halo::eglAvailable()) {
        try {
            return halo::createHeadlessContext(halo::ContextKind::EGL);
        } catch (const halo::Error& e) {
            eglError = e.what();
        }
    }
    try {
        return halo::createHeadlessContext(halo::ContextKind::OSMesa);
    } catch (const halo::Error& e) {
        throw halo::ContextError(std::string(e.what()) + (eglError.empty() ? "" : "; EGL: " + eglError));
    }
}

} // namespace

RenderService::RenderService(QObject* parent) : QObject(parent) {
    std::promise<void> started;
    auto f = started.get_future();
    thread_ = std::thread([this, &started] { run(&started); });
    f.wait();
}

RenderService::~RenderService() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        cancelView_ = true;
        cancelExport_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void RenderService::run(std::promise<void>* started) {
    std::unique_ptr<halo::GLContext> ctx;
    std::unique_ptr<halo::Renderer> renderer;
    try {
        ctx = makeContext();
        renderer = std::make_unique<halo::Renderer>(ctx->loader());
        maxTexture_ = renderer->max3DTextureSize();
        description_ = QString::fromStdString(ctx->description());
    } catch (const std::exception& e) {
        error_ = QString::fromStdString(e.what());
        renderer.reset();
        ctx.reset();
    }
    started->set_value();
    if (!renderer) return;
    renderer_ = renderer.get();
    for (;;) {
        std::function<void()> task;
        std::optional<Job> job;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || !tasks_.empty() || export_ || view_; });
            if (stop_) break;
            if (!tasks_.empty()) {
                task = std::move(tasks_.front());
                tasks_.pop_front();
            } else if (export_) {
                job = std::move(export_);
                export_.reset();
                cancelExport_ = false;
            } else {
                job = std::move(view_);
                view_.reset();
                cancelView_ = false;
            }
            if (job) {
                runningKind_ = job->kind;
                running_ = true;
            }
        }
        if (task) task();
        else render(*job);
    }
    renderer_ = nullptr;
    renderer.reset();
    ctx.reset();
}

void RenderService::render(const Job& job) {
    auto r = std::make_shared<FrameResult>();
    r->id = job.id;
    r->kind = job.kind;
    r->revision = job.revision;
    r->width = job.w;
    r->height = job.h;
    halo::RenderOptions opt;
    int lastPercent = -1;
    opt.progress = [&](double f) {
        if (job.kind == FrameKind::Export) {
            if (cancelExport_ || stop_) return false;
        } else if (cancelView_ || stop_) {
            return false;
        } else if (job.kind == FrameKind::Full) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (view_ || export_ || !tasks_.empty()) return false;  // out of date, or something comes first
        }
        const int percent = int(f * 100);
        if (job.kind != FrameKind::Preview && percent != lastPercent) {
            lastPercent = percent;
            const quint64 id = job.id;
            const FrameKind kind = job.kind;
            QMetaObject::invokeMethod(this, [this, id, kind, f] { emit progress(id, kind, f); }, Qt::QueuedConnection);
        }
        return true;
    };
    try {
        if (!renderer_->volume()) throw halo::RenderError("no volume loaded");
        if (job.kind == FrameKind::Export) {
            // An export resolves auto reconstruction: smooth on thick slices and where a voxel
            // spans a few pixels (Scene.h).
            halo::Scene scene = job.scene;
            const halo::Volume& vol = *renderer_->volume();
            scene.render.reconstruction =
                halo::resolveExportReconstruction(scene.render.reconstruction, vol, halo::voxelPixels(scene.camera, vol, job.w, job.h));
            // Figures beyond one tile render in tiles with a margin for the halos' reach
            // (TiledRender.h): the GL targets stay at tile size whatever the figure's.
            halo::TileOptions to;
            to.progress = opt.progress;
            // A halo figure below the reference size renders at twice the size, box-downsampled:
            // its halo lines as smooth as a large export's (exportSupersample, Scene.h).
            to.supersample = halo::exportSupersample(scene, job.w, job.h);
            const auto t0 = std::chrono::steady_clock::now();
            if (job.turntable) {
                halo::TurntableOutput out;
                out.path = job.output;
                out.image.alpha = scene.render.transparentBackground;
                out.progress = [&](int done, int n) { return opt.progress(double(done) / n); };
                out.supersample = halo::untiledSupersample(scene, job.w, job.h, to.supersample, to.maxTile);
                opt.progress(0.0);
                halo::renderTurntable(*renderer_, scene, *job.turntable, out);
            } else if (job.layers) {
                r->layers = halo::renderLayers(*renderer_, scene, job.w, job.h, to);
                if (scene.annotations.any()) {
                    const halo::Image flat = halo::flattenLayers(r->layers);
                    r->layers.push_back({"Annotations", halo::annotationLayer(annotationLayout(scene, flat))});
                }
            } else {
                r->image = halo::renderTiledImage(*renderer_, scene, job.w, job.h, to);
                annotate(scene, r->image, false);
            }
            r->stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        } else {
            r->stats = renderer_->render(job.scene, job.w, job.h, opt);
            halo::Image frame = renderer_->readImage();
            annotate(job.scene, frame, true);  // the view shows the figure's annotations as the export draws them
            r->display = toDisplay(frame);
        }
    } catch (const halo::Cancelled&) {
        r->cancelled = true;
    } catch (const std::exception& e) {
        r->error = QString::fromStdString(e.what());
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        running_ = false;
    }
    const bool view = job.kind != FrameKind::Export && !r->cancelled && r->error.isEmpty();
    const std::vector<std::string> features = r->stats.features;
    post(std::move(r));
    if (view && !warmed_.count({int(job.kind), features})) warmIdle(job, features);
}

void RenderService::warmIdle(const Job& job, const std::vector<std::string>& features) {
    auto asked = [this] {
        std::lock_guard<std::mutex> lock(mutex_);
        return stop_ || view_ || export_ || !tasks_.empty();
    };
    std::vector<std::vector<std::string>> seen;
    halo::WarmOptions wo;
    wo.stop = asked;
    wo.features = &seen;
    try {
        halo::warmPrograms(*renderer_, job.scene, job.w, job.h, wo);
    } catch (const std::exception&) {
        return;  // a warm-up frame that fails compiles nothing the view needs; its own frames say why
    }
    if (asked()) return;  // cut short: warmed again after the next frame
    if (warmed_.size() > 256) warmed_.clear();  // a long session's scenes: bounded, as the program cache is
    warmed_.insert({int(job.kind), features});
    // The scenes one edit away (after the frame's own) count as warmed: the edits between them
    // (a type switched and back) need no warm-up. A template's scene does not: its own edits
    // are warmed when it is shown.
    const std::size_t near = std::min(seen.size(), 1 + halo::oneEditAway(job.scene).size());
    for (std::size_t i = 0; i < near; ++i) warmed_.insert({int(job.kind), seen[i]});
}

// The scene's annotations laid out over a whole figure (its own pixels say where its content is).
halo::AnnotationLayout RenderService::annotationLayout(const halo::Scene& scene, const halo::Image& figure) const {
    halo::AnnotationInputs in;
    in.orientationKnown = halo::sceneOrientationKnown(scene, *renderer_->volume());
    in.preview = &figure;
    halo::AnnotationLayout l = halo::layoutAnnotations(scene, figure.width, figure.height, in);
    halo::layoutCallouts(l, scene, *renderer_->volume());  // the anchored ones (the Labels dock anchors them)
    return l;
}

void RenderService::annotate(const halo::Scene& scene, halo::Image& figure, bool view) const {
    if (!scene.annotations.any()) return;
    halo::AnnotationLayout l;
    try {
        l = annotationLayout(scene, figure);
    } catch (const halo::InputError&) {
        if (!view) throw;  // an export says why (a scale bar too long for the figure)
        return;            // the view shows the frame without them (the panel can be fixed live)
    }
    halo::Canvas c(figure);
    halo::drawAnnotations(c, l);
}

void RenderService::post(FrameResultPtr r) {
    QMetaObject::invokeMethod(this, [this, r] { emit frameReady(r); }, Qt::QueuedConnection);
}

bool RenderService::setVolume(std::shared_ptr<const halo::Volume> v, QString* error) {
    if (!ok()) {
        if (error) *error = error_;
        return false;
    }
    if (!v || v == volume_) return true;
    // Frames of the old volume are of no use.
    if (!runOnWorker([v](halo::Renderer& r) { r.setVolume(v); }, error)) return false;
    volume_ = std::move(v);
    return true;
}

bool RenderService::setLabels(std::shared_ptr<const halo::LabelMap> labels, QString* error) {
    if (!ok()) {
        if (error) *error = error_;
        return false;
    }
    if (labels == labels_) return true;
    if (!runOnWorker([labels](halo::Renderer& r) { r.setLabels(labels); }, error)) return false;
    labels_ = std::move(labels);
    return true;
}

bool RenderService::runOnWorker(const std::function<void(halo::Renderer&)>& task, QString* error) {
    std::promise<QString> done;
    auto f = done.get_future();
    {
        std::lock_guard<std::mutex> lock(mutex_);
        cancelView_ = true;  // the view's frames in flight are abandoned
        dropQueuedView();
        tasks_.push_back([this, &task, &done] {
            try {
                task(*renderer_);
                done.set_value({});
            } catch (const std::exception& e) {
                done.set_value(QString::fromStdString(e.what()));
            }
        });
    }
    wake_.notify_all();
    const QString msg = f.get();
    if (!msg.isEmpty() && error) *error = msg;
    return msg.isEmpty();
}

quint64 RenderService::requestFrame(const halo::Scene& s, int w, int h, FrameKind kind, quint64 revision) {
    const quint64 id = nextId_++;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        dropQueuedView();
        view_ = Job{id, kind, revision, s, w, h};
    }
    wake_.notify_all();
    return id;
}

void RenderService::cancelViewFrames() {
    std::lock_guard<std::mutex> lock(mutex_);
    dropQueuedView();
    cancelView_ = true;
}

void RenderService::dropQueuedView() {
    // A dropped request is answered as cancelled, as one the worker abandons: the view waits for
    // an answer to its preview before it asks for another (the studio under random use, issue 41:
    // a drag begun while a preview was queued dropped it unanswered, and the view never refined).
    if (!view_) return;
    auto r = std::make_shared<FrameResult>();
    r->id = view_->id;
    r->kind = view_->kind;
    r->revision = view_->revision;
    r->width = view_->w;
    r->height = view_->h;
    r->cancelled = true;
    view_.reset();
    post(std::move(r));
}

quint64 RenderService::requestExport(const halo::Scene& s, int w, int h, bool layers) {
    const quint64 id = nextId_++;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        export_ = Job{id, FrameKind::Export, 0, s, w, h, layers};
    }
    wake_.notify_all();
    return id;
}

quint64 RenderService::requestTurntable(const halo::Scene& s, const halo::Turntable& t, const QString& path) {
    const quint64 id = nextId_++;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        Job j{id, FrameKind::Export, 0, s, s.width, s.height, false};
        j.turntable = t;
        j.output = path.toStdString();
        export_ = std::move(j);
    }
    wake_.notify_all();
    return id;
}

void RenderService::cancelExport() { cancelExport_ = true; }

bool RenderService::refining() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return (view_ && view_->kind == FrameKind::Full) || (running_ && runningKind_ == FrameKind::Full);
}

bool RenderService::exporting() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return export_.has_value() || (running_ && runningKind_ == FrameKind::Export);
}

} // namespace studio
