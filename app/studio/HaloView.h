#pragma once
// The render library in a QOpenGLWidget. While the user drags or edits it renders a preview at
// reduced resolution and larger sample distance; once idle it renders the full frame, which can
// be interrupted (an edit, Esc) because the renderer's progress callback keeps the event loop
// running. Navigation: left-drag orbits, right/middle-drag (or Shift-left) pans, the wheel zooms.
// The focus tool (or Ctrl-click) places the current halo's focus point by picking.
#include <functional>
#include <memory>

#include <QOpenGLWidget>
#include <QTimer>

#include "halo/Image.h"

namespace halo { class Renderer; class Volume; struct Scene; }
class QOpenGLFramebufferObject;

namespace studio {

class FocusOverlay;
class SceneModel;

class HaloView : public QOpenGLWidget {
    Q_OBJECT
public:
    enum class Tool { Navigate, Focus };
    explicit HaloView(SceneModel* model, QWidget* parent = nullptr);
    ~HaloView() override;

    Tool tool() const { return tool_; }
    void setTool(Tool t);
    /// Preview resolution is 1/divisor of the view's (2, 4 or 8).
    void setPreviewDivisor(int d);
    int previewDivisor() const { return divisor_; }

    /// True once the GL context and the renderer exist.
    bool ready() const { return renderer_ != nullptr; }
    QString contextError() const { return contextError_; }
    /// True while a refined frame is being rendered (events are processed meanwhile).
    bool busy() const { return rendering_; }
    /// Runs `f` now, or right after the frame being rendered is abandoned.
    void runWhenIdle(std::function<void()> f);

    /// Uploads a volume the model is about to take; false with the renderer's message when the
    /// GPU cannot hold it (the old volume stays). Without a context yet, it is uploaded later.
    bool uploadVolume(std::shared_ptr<const halo::Volume> v, QString* error);
    /// GL_MAX_3D_TEXTURE_SIZE of the view's context (2048 before it exists).
    int maxTextureSize() const { return maxTexture_; }
    /// Whether a volume fits this context's 3D texture limit per axis.
    bool canUpload(const std::shared_ptr<const halo::Volume>& v) const;
    /// Renders a scene at w x h in this view's context, for export. Throws halo::Error and
    /// halo::Cancelled (from progress). Must not be called while busy() (see runWhenIdle).
    halo::Image renderImage(const halo::Scene& s, int w, int h, const std::function<bool(double)>& progress);

    /// Places the current halo's focus where the ray through a widget position first meets a
    /// visible structure; false when it misses (or there is no halo).
    bool placeFocusAt(QPointF widgetPos);
    double aspect() const;
    /// Whether the last frame on screen is the refined one.
    bool refined() const { return lastRefined_ && !frameDirty_; }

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
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void keyPressEvent(QKeyEvent*) override;
    void resizeEvent(QResizeEvent*) override;

private:
    enum class Drag { None, Orbit, Pan, FocusRadius, FocusTransition };
    void sceneChanged();
    void abandonFrame();
    void refine();
    void renderPreview();
    void drawLastFrame();
    void unbindWidgetFramebuffer();
    void syncVolume();
    halo::Scene viewScene() const;
    QSize fullSize() const;
    double mmPerPixel(double depth) const;

    SceneModel* model_;
    std::unique_ptr<halo::Renderer> renderer_;
    int maxTexture_ = 2048;
    std::unique_ptr<QOpenGLFramebufferObject> previewFbo_;
    FocusOverlay* overlay_;
    QString contextError_;
    Tool tool_ = Tool::Navigate;
    int divisor_ = 4;
    QTimer idle_, wheelEnd_;
    bool rendering_ = false, cancel_ = false, clobbered_ = false;
    bool frameDirty_ = true, needRefine_ = true, lastRefined_ = false, announced_ = false;
    QSize lastSize_;
    std::vector<std::function<void()>> whenIdle_;
    Drag drag_ = Drag::None;
    QPointF pressPos_, lastPos_;
    double focusDepth_ = 0;
    bool wheeling_ = false;
};

} // namespace studio
