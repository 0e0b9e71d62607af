#pragma once
// Open DICOM: the series a folder, patient CD or DICOMDIR holds, one row each - a thumbnail of its
// middle slice, modality, series number, description, slices, size, date, patient and study. The
// thumbnails are made in a worker thread once the dialog shows, one series at a time; closing the
// dialog stops the work (after the one in hand).
#include <QDialog>

#include <atomic>
#include <functional>
#include <thread>
#include <vector>

#include "halo/VolumeIO.h"

class QDialogButtonBox;
class QImage;
class QTableWidget;

namespace studio {

class SeriesDialog : public QDialog {
    Q_OBJECT
public:
    /// Makes a series' thumbnail of at most maxSize pixels a side; throws halo::Error when it
    /// cannot (the row then shows a placeholder and the error as its tooltip).
    using Thumbnailer = std::function<halo::SeriesThumbnail(const halo::DicomSeriesInfo&, int maxSize)>;
    static constexpr int kThumbnailSize = 96;

    /// `series` as listDicomSeries gives them (largest first; the first row is selected).
    /// `thumbnailer` defaults to halo::dicomSeriesThumbnail.
    explicit SeriesDialog(std::vector<halo::DicomSeriesInfo> series, QWidget* parent = nullptr,
                          Thumbnailer thumbnailer = {});
    ~SeriesDialog() override;

    /// Asks which series to open: its index in `series`, or -1 when the user cancelled.
    static int pick(const std::vector<halo::DicomSeriesInfo>& series, QWidget* parent);

    /// The selected row (= index in the series given), -1 when none.
    int selectedIndex() const;
    /// Rows whose thumbnail is in place or has failed.
    int thumbnailsDone() const { return done_; }
    QTableWidget* table() const { return table_; }
    /// Closing (accepted or not) stops the thumbnails' work, after the one in hand.
    void done(int result) override;

signals:
    void thumbnailsFinished();

protected:
    void showEvent(QShowEvent* event) override;

private:
    void startThumbnails();
    void stopThumbnails();
    void setThumbnail(int row, const QImage& image, const QString& error);

    std::vector<halo::DicomSeriesInfo> series_;
    Thumbnailer thumbnailer_;
    QTableWidget* table_;
    QDialogButtonBox* buttons_;
    std::thread worker_;
    std::atomic<bool> stop_{false};
    bool started_ = false;
    int done_ = 0;
};

} // namespace studio
