#pragma once
// The view: a QOpenGLWidget that shows the last finished frame of the render worker
// (RenderService) and never a blank one. While the user drags or edits, the worker renders
// previews at reduced resolution and larger sample distance; once idle it renders the full frame,
// which a newer edit (or Esc) abandons. The GUI thread never waits for a frame. Navigation:
// left-drag orbits, right/middle-drag (or Shift-left) pans, the wheel zooms. The focus tool (or
// Ctrl-click) places the current halo's focus point by picking, then hands back to navigation.
#include <functional>
#include <memory>
#include <utility>

#include <QOpenGLWidget>
#include <QTimer>

#include <QImage>

#include "halo/Curves.h"
#include "halo/Image.h"

namespace halo { class Renderer; class Volume; struct Scene; }
class QPainter;

namespace studio {

class FocusOverlay;
class RenderService;
class SceneModel;
struct FrameResult;

class HaloView : public QOpenGLWidget {
    Q_OBJECT
public:
    enum class Tool { Navigate, Focus, Cut };
    explicit HaloView(SceneModel* model, QWidget* parent = nullptr);
    ~HaloView() override;

    Tool tool() const { return tool_; }
    /// Ctrl+right-drag sets window/level on the transfer function: the level shift
    /// (normalised value) and the width factor (halo::windowLevel) of a drag of (dx, dy) pixels
    /// from where it began (right: higher level; up: narrower).
    std::pair<double, double> windowLevelOf(double dx, double dy) const;
    void setTool(Tool t);
    /// Preview resolution is 1/divisor of the view's (2, 4 or 8).
    void setPreviewDivisor(int d);
    int previewDivisor() const { return divisor_; }

    /// True once the render worker has its GL context and renderer.
    bool ready() const;
    QString contextError() const;
    /// True while a full frame is being rendered or waits to be.
    bool busy() const;
    /// The render worker (exports go through it too).
    RenderService* service() const { return service_; }

    /// Uploads a volume the model is about to take; false with the renderer's message when the
    /// GPU cannot hold it (the old volume stays). Without a context yet, it is uploaded later.
    bool uploadVolume(std::shared_ptr<const halo::Volume> v, QString* error);
    /// GL_MAX_3D_TEXTURE_SIZE of the view's context (2048 before it exists).
    int maxTextureSize() const;
    /// Whether a volume fits this context's 3D textures: past the limit on one axis at most (it is
    /// then held as several textures along that axis).
    bool canUpload(const std::shared_ptr<const halo::Volume>& v) const;
    /// A small L/P/S axis marker in the view's corner (not in exported figures).
    void setOrientationMarker(bool on);
    /// Shows the frame a figure of this size renders (ExportFrame.h), the view dimmed outside it,
    /// while the export dialog is open; an empty size hides it.
    void setExportFrame(QSize figure);
    QSize exportFrame() const { return exportFrame_; }
    /// Whether the marker labels its axes with patient letters: only while the orientation is
    /// known (halo::sceneOrientationKnown); a guess shows the axes and a "?".
    bool markerShowsPatientLetters() const;
    /// The frame on screen (8-bit, top-down); null before the first one.
    QImage lastFrame() const { return last_; }

    /// Places the current halo's focus where the ray through a widget position first meets a
    /// visible structure; false when it misses (or there is no halo).
    bool placeFocusAt(QPointF widgetPos);
    double aspect() const;
    /// Whether the last frame on screen is the refined one.
    bool refined() const { return lastRefined_ && shownRevision_ == revision_; }

public slots:
    /// Abandons the full frame in progress and stays with the preview until the next edit.
    void cancelRefine();

signals:
    void frameInfo(const QString& text);
    /// Fraction of the refined frame done; negative when it ended or was abandoned.
    void refineProgress(double fraction);
    void refinedFrameShown();
    void errorOccurred(const QString& title, const QString& message);
    void statusMessage(const QString& text);
    void toolChanged(Tool t);

protected:
    void paintGL() override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void keyPressEvent(QKeyEvent*) override;
    void resizeEvent(QResizeEvent*) override;

private:
    enum class Drag { None, Orbit, Pan, FocusRadius, FocusTransition, Cut, WindowLevel };
    void sceneChanged();
    void refine();
    void requestPreview();
    void frameReady(const std::shared_ptr<const FrameResult>& r);
    void syncVolume();
    void drawOrientationMarker(QPainter& p) const;
    void drawCutHandles(QPainter& p) const;
    /// The Cut tool: the handle under a widget position, or -1.
    int cutHandleAt(QPointF pos) const;
    halo::Scene viewScene() const;
    QSize fullSize() const;
    double mmPerPixel(double depth) const;

    SceneModel* model_;
    RenderService* service_;
    FocusOverlay* overlay_;
    Tool tool_ = Tool::Navigate;
    int cutHandle_ = -1;  // the handle a Cut drag moves (an index of halo::cutHandles)
    int divisor_ = 4;
    QTimer idle_, wheelEnd_;
    quint64 revision_ = 1;        // bumped by every change of what the view should show
    quint64 shownRevision_ = 0;   // the revision of the frame on screen
    quint64 fullId_ = 0;          // the full frame asked for last
    bool needRefine_ = true, lastRefined_ = false, previewInFlight_ = false, previewWanted_ = false;
    QImage last_;
    bool marker_ = true;
    QSize exportFrame_;
    Drag drag_ = Drag::None;
    halo::ColorRamp windowLevelStart_;  // the transfer function when a window/level drag began
    QPointF pressPos_, lastPos_;
    double focusDepth_ = 0;
    bool wheeling_ = false;
};

} // namespace studio
