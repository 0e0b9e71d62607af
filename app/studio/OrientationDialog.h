#pragma once
// Set orientation…: the six standard views of the volume as it is shown now, small, and two
// clicks: the view that shows the face, then the one that shows the top of the head. From them
// halo::orientationFromViews gives the orientation code with which the anterior view shows the
// face upright. The dialog only computes the code; the caller applies it (one undo step).
//
// The thumbnails render one after another as exports on the view's RenderService, through the
// preview path (halo::previewFrame: a preview's sample distance), with the scene's transfer
// function and no halos, so the view keeps its own frames meanwhile.
#include <QDialog>

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "RenderService.h"
#include "halo/Camera.h"
#include "halo/Scene.h"

class QLabel;
class QPushButton;
class QToolButton;

namespace halo { class Volume; }

namespace studio {

class OrientationDialog : public QDialog {
    Q_OBJECT
public:
    static constexpr int kThumbnailSize = 160;

    OrientationDialog(const halo::Scene& scene, std::shared_ptr<const halo::Volume> volume, RenderService* service,
                      QWidget* parent = nullptr);

    /// The code the two picks give (nullopt until both are made).
    const std::optional<std::string>& code() const { return code_; }
    /// The step the dialog is at: 0 the face, 1 the top of the head, 2 done (OK enabled).
    int step() const { return step_; }
    /// Thumbnails rendered so far (6 when all are shown; a failed one counts and says why).
    int thumbnailsDone() const { return done_; }
    /// The button of a view's thumbnail (tests click it).
    QToolButton* viewButton(halo::StandardView v) const;
    /// What the dialog says under the views: the step's request, a rejection or the result.
    QString message() const;

public slots:
    /// A click on a view's thumbnail: the face's view at step 0, the top's at step 1.
    void pick(halo::StandardView v);
    /// Back to step 0.
    void startOver();

private:
    void requestNext();
    void thumbnailReady(const FrameResultPtr& r);
    void showStep();

    halo::Scene scene_;
    std::shared_ptr<const halo::Volume> volume_;
    RenderService* service_;
    std::array<QToolButton*, 6> buttons_{};
    QLabel* stepLabel_;
    QLabel* message_;
    QPushButton* ok_;
    int step_ = 0;
    halo::StandardView front_ = halo::StandardView::Anterior;
    std::optional<std::string> code_;
    int next_ = 0;          // the next thumbnail to request
    int done_ = 0;
    quint64 pending_ = 0;   // the export id of the thumbnail being rendered
};

} // namespace studio
