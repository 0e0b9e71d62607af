#pragma once
// The studio's renderer on a thread of its own, in a headless OpenGL context (EGL, else OSMesa:
// the contexts halo-render uses), so the window never waits for a frame and never re-enters the
// event loop from inside one. View frames and exported figures go through the same
// halo::Renderer; results come back as queued signals on the GUI thread.
//
// Scheduling: an export runs before any view frame. Of the view frames only the newest request
// waits; a full frame in progress is abandoned when a newer view request or an export arrives,
// a preview in progress is finished (previews are short, and a drag should see frames).
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include <QImage>
#include <QObject>
#include <QString>

#include "halo/Animation.h"
#include "halo/Annotations.h"
#include "halo/Image.h"
#include "halo/Layers.h"
#include "halo/LabelMap.h"
#include "halo/Renderer.h"
#include "halo/Scene.h"

namespace halo { class Volume; }

namespace studio {

enum class FrameKind { Preview, Full, Export };

struct FrameResult {
    quint64 id = 0;
    FrameKind kind = FrameKind::Preview;
    quint64 revision = 0;     ///< the caller's tag (the view's scene revision)
    int width = 0, height = 0;
    halo::Image image;        ///< exports: premultiplied float, bottom-up
    std::vector<halo::Layer> layers;  ///< layered exports: the figure's layers instead
    QImage display;           ///< view frames: 8-bit, top-down, premultiplied
    halo::FrameStats stats;
    QString error;            ///< empty when the frame finished
    bool cancelled = false;
};
using FrameResultPtr = std::shared_ptr<const FrameResult>;

class RenderService : public QObject {
    Q_OBJECT
public:
    explicit RenderService(QObject* parent = nullptr);
    ~RenderService() override;

    /// False when no context could be made (see error()).
    bool ok() const { return error_.isEmpty(); }
    QString error() const { return error_; }
    QString contextDescription() const { return description_; }
    int maxTextureSize() const { return maxTexture_; }

    /// Uploads on the worker and waits for it (frames in progress are abandoned first). False
    /// with the renderer's message when the GPU cannot hold the volume; the old one stays.
    bool setVolume(std::shared_ptr<const halo::Volume> v, QString* error);
    const halo::Volume* volume() const { return volume_.get(); }
    /// The label map on the worker's renderer (null removes it), like setVolume.
    bool setLabels(std::shared_ptr<const halo::LabelMap> labels, QString* error);
    /// Runs `task` on the worker's renderer and waits for it (the view's frames in flight are
    /// abandoned first); false with the task's message when it throws.
    bool runOnWorker(const std::function<void(halo::Renderer&)>& task, QString* error);
    const halo::LabelMap* labels() const { return labels_.get(); }

    /// A view frame of `kind` Preview or Full; replaces a view request still waiting.
    quint64 requestFrame(const halo::Scene& s, int w, int h, FrameKind kind, quint64 revision);
    /// Drops the waiting view request and abandons a full frame in progress.
    void cancelViewFrames();
    /// An exported figure at w x h (any size the GL limits allow).
    quint64 requestExport(const halo::Scene& s, int w, int h, bool layers = false);
    /// A turntable (Animation.h) written to `path` (an .mp4 or a frame pattern) as an export:
    /// progress is frames done over frames, cancelExport() stops it after the current frame.
    quint64 requestTurntable(const halo::Scene& s, const halo::Turntable& t, const QString& path);
    void cancelExport();
    /// Whether a full view frame is being rendered or waits.
    bool refining() const;
    bool exporting() const;

signals:
    void frameReady(const studio::FrameResultPtr& result);
    /// Fraction done of a full frame or an export.
    void progress(quint64 id, studio::FrameKind kind, double fraction);

private:
    struct Job {
        quint64 id = 0;
        FrameKind kind = FrameKind::Preview;
        quint64 revision = 0;
        halo::Scene scene;
        int w = 0, h = 0;
        bool layers = false;  ///< an export as layers (Layers.h)
        std::optional<halo::Turntable> turntable{};  ///< an animation to `output` instead of a figure
        std::string output{};
    };
    void run(std::promise<void>* started);
    void render(const Job& job);
    void post(FrameResultPtr r);
    /// After a view frame whose slab program was not warmed yet: the programs one edit and one
    /// built-in template away from its scene at its size (halo/WarmPrograms.h), so the next
    /// drag, type switch or template compiles none. Yields (ends, to start again after the next
    /// frame) when a frame, an export or a task arrives, between warm frames and their chunks.
    void warmIdle(const Job& job, const std::vector<std::string>& features);
    /// Drops the view's request not yet started, answering it as cancelled. Under mutex_.
    void dropQueuedView();
    halo::AnnotationLayout annotationLayout(const halo::Scene& scene, const halo::Image& figure) const;
    /// Draws the scene's annotations (scale bar, letters, anchored callouts) over a whole figure or view frame.
    /// A view frame leaves out what does not fit it; an export throws InputError saying why.
    void annotate(const halo::Scene& scene, halo::Image& figure, bool view) const;

    std::thread thread_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::atomic<bool> stop_{false};
    bool running_ = false;  // a job is being rendered (guarded by mutex_)
    std::optional<Job> view_, export_;
    std::deque<std::function<void()>> tasks_;
    std::atomic<quint64> nextId_{1};
    std::atomic<bool> cancelView_{false}, cancelExport_{false};
    FrameKind runningKind_ = FrameKind::Preview;  // guarded by mutex_
    /// The worker's: the slab programs (their features, by frame kind) warmIdle has warmed.
    std::set<std::pair<int, std::vector<std::string>>> warmed_;
    halo::Renderer* renderer_ = nullptr;          // the worker's
    std::shared_ptr<const halo::Volume> volume_;  // GUI thread's view of what is uploaded
    std::shared_ptr<const halo::LabelMap> labels_;
    QString error_, description_;
    int maxTexture_ = 2048;
};

} // namespace studio
