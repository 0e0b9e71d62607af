// The Open DICOM series browser on the offscreen platform: a row a series with a thumbnail of
// its middle slice, made after the dialog shows; picking a row, cancelling, and closing while
// thumbnails load (the work stops). Writes a picture of the dialog to test-output/studio. And
// the open's other question: a downsampled load accepted is recorded in the scene.
#include <QApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>
#include <QTimer>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "DocumentIO.h"
#include "SeriesDialog.h"
#include "halo/SceneSetup.h"
#include "TestFiles.h"
#include "halo/Error.h"
#include "halo/VolumeIO.h"

using namespace studio;
using halo::test::DicomSliceSpec;

namespace {

QString outDir() {
    const QString d = QStringLiteral(HALO_TEST_OUTPUT) + "/studio";
    QDir().mkpath(d);
    return d;
}

/// A CT phantom, 5 axial slices of 80 x 64 pixels of 0.6 mm: air, an elliptic head of soft
/// tissue in a skull, and a bright spot that moves from left to right with the slice.
void writeCtPhantom(const std::string& dir) {
    for (int k = 0; k < 5; ++k) {
        DicomSliceSpec s;
        s.seriesUid = "1.2.3.710";
        s.modality = "CT";
        s.description = "Head phantom 0.6 mm";
        s.patient = "Phantom^Halo";
        s.seriesNumber = 3;
        s.rows = 64;
        s.cols = 80;
        s.pixelSpacing = {0.6, 0.6};
        s.position = {0, 0, 3.0 * k};
        s.instance = k + 1;
        s.intercept = "-1024";
        std::vector<std::uint16_t> px(std::size_t(s.rows) * s.cols);
        for (int y = 0; y < s.rows; ++y)
            for (int x = 0; x < s.cols; ++x) {
                const double r = std::hypot((x - 40) / 34.0, (y - 32) / 27.0);
                const double spot = std::hypot(x - (20 + 10 * k), y - 32.0);
                int hu = r > 1 ? -1000 : r > 0.88 ? 1200 : 40 + int(8 * std::sin(x * 0.3) * std::cos(y * 0.25));
                if (r <= 0.88 && spot < 5) hu = 600;
                px[std::size_t(y) * s.cols + x] = std::uint16_t(hu + 1024);
            }
        halo::test::writeDicomSlice(dir + "/ct" + std::to_string(k) + ".dcm", s, px);
    }
}

/// An MR-like series, 3 sagittal slices of 48 x 32 pixels of 1 x 1.5 mm (rows x columns): a
/// smooth blob.
void writeMrBlob(const std::string& dir) {
    for (int k = 0; k < 3; ++k) {
        DicomSliceSpec s;
        s.seriesUid = "1.2.3.720";
        s.modality = "MR";
        s.description = "T1 sag";
        s.seriesNumber = 7;
        s.rows = 48;
        s.cols = 32;
        s.pixelSpacing = {1.0, 1.5};
        const double sag[6] = {0, 1, 0, 0, 0, -1};
        std::copy(sag, sag + 6, s.orientation);
        s.position = {4.0 * k, 0, 0};
        s.instance = k + 1;
        std::vector<std::uint16_t> px(std::size_t(s.rows) * s.cols);
        for (int y = 0; y < s.rows; ++y)
            for (int x = 0; x < s.cols; ++x)
                px[std::size_t(y) * s.cols + x] =
                    std::uint16_t(2000 * std::exp(-(std::pow((x - 16) / 9.0, 2) + std::pow((y - 24) / 14.0, 2))) + 50 * k);
        halo::test::writeDicomSlice(dir + "/mr" + std::to_string(k) + ".dcm", s, px);
    }
}

QPushButton* okButton(SeriesDialog& d) {
    return d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
}

} // namespace

class TestSeriesDialog : public QObject {
    Q_OBJECT
private slots:
    void rowsThumbnailsAndPick() {
        halo::test::TempDir t("seriesdlg");
        writeCtPhantom(t.sub("ct"));
        writeMrBlob(t.sub("mr"));
        const auto series = halo::listDicomSeries(t.path().string());
        QCOMPARE(int(series.size()), 2);
        SeriesDialog d(series);
        QTableWidget* table = d.table();
        QCOMPARE(table->rowCount(), 2);
        QCOMPARE(d.selectedIndex(), 0);  // the first (largest) series
        QCOMPARE(d.thumbnailsDone(), 0); // nothing made before the dialog shows
        d.show();
        QTRY_COMPARE_WITH_TIMEOUT(d.thumbnailsDone(), 2, 10000);
        for (int r = 0; r < 2; ++r) {
            QTableWidgetItem* thumb = table->item(r, 0);
            QVERIFY(!thumb->icon().isNull());
            QCOMPARE(thumb->data(Qt::UserRole).toInt(), 1);  // a thumbnail, not the placeholder
            QVERIFY(!thumb->icon().pixmap(SeriesDialog::kThumbnailSize).isNull());
        }
        QCOMPARE(table->item(0, 1)->text(), QString("CT"));
        QCOMPARE(table->item(0, 4)->text(), QString("5"));
        QCOMPARE(table->item(0, 3)->text(), QString("Head phantom 0.6 mm"));
        QCOMPARE(table->item(0, 5)->text(), QString("80×64"));
        QCOMPARE(table->item(0, 6)->text(), QString("2026-12-15"));
        QCOMPARE(table->item(0, 7)->text(), QString("Phantom Halo"));
        QCOMPARE(table->item(1, 1)->text(), QString("MR"));
        QCOMPARE(table->item(1, 4)->text(), QString("3"));
        // The CT thumbnail is the middle slice: its spot in the middle, where slice 0 has none.
        const QImage ct = table->item(0, 0)->icon().pixmap(SeriesDialog::kThumbnailSize).toImage();
        QCOMPARE(ct.width(), 96);  // 48 x 38.4 mm: 80 x 64 pixels, shown at the thumbnails' size
        QVERIFY(std::abs(ct.height() - 77) <= 1);
        QVERIFY(qGray(ct.pixel(48, 38)) > qGray(ct.pixel(24, 38)) + 40);

        table->selectRow(1);
        QCOMPARE(d.selectedIndex(), 1);
        okButton(d)->click();
        QCOMPARE(d.result(), int(QDialog::Accepted));
        QCOMPARE(d.selectedIndex(), 1);
    }

    void pickReturnsTheRowOrMinusOne() {
        halo::test::TempDir t("seriespick");
        writeCtPhantom(t.sub("ct"));
        writeMrBlob(t.sub("mr"));
        const auto series = halo::listDicomSeries(t.path().string());
        QCOMPARE(int(series.size()), 2);
        // OK on the second row.
        QTimer::singleShot(0, [] {
            auto* d = qobject_cast<SeriesDialog*>(QApplication::activeModalWidget());
            QVERIFY(d);
            d->table()->selectRow(1);
            okButton(*d)->click();
        });
        QCOMPARE(SeriesDialog::pick(series, nullptr), 1);
        // A double-click on the second row.
        QTimer::singleShot(0, [] {
            auto* d = qobject_cast<SeriesDialog*>(QApplication::activeModalWidget());
            QVERIFY(d);
            QWidget* vp = d->table()->viewport();
            const QPointF at = d->table()->visualRect(d->table()->model()->index(1, 3)).center();
            for (const QEvent::Type type : {QEvent::MouseButtonPress, QEvent::MouseButtonRelease,
                                            QEvent::MouseButtonDblClick, QEvent::MouseButtonRelease}) {
                QMouseEvent e(type, at, vp->mapToGlobal(at), Qt::LeftButton,
                              type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton, {});
                QCoreApplication::sendEvent(vp, &e);
            }
            QTimer::singleShot(3000, d, [d] { d->reject(); });  // not picked: -1 fails the test
        });
        QCOMPARE(SeriesDialog::pick(series, nullptr), 1);
        // Cancel.
        QTimer::singleShot(0, [] {
            auto* d = qobject_cast<SeriesDialog*>(QApplication::activeModalWidget());
            QVERIFY(d);
            d->reject();
        });
        QCOMPARE(SeriesDialog::pick(series, nullptr), -1);
    }

    void closingStopsTheThumbnails() {
        std::vector<halo::DicomSeriesInfo> series(8);
        for (std::size_t i = 0; i < series.size(); ++i) series[i].uid = "1.2." + std::to_string(i);
        std::atomic<int> calls{0};
        SeriesDialog d(series, nullptr, [&calls](const halo::DicomSeriesInfo& s, int) -> halo::SeriesThumbnail {
            ++calls;
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            if (s.uid == "1.2.1") throw halo::InputError("/cd/1.2.1/im1: not readable as DICOM");
            halo::SeriesThumbnail t;
            t.width = 2;
            t.height = 1;
            t.rgb = {0, 0, 0, 255, 255, 255};
            return t;
        });
        d.show();
        QTRY_VERIFY_WITH_TIMEOUT(d.thumbnailsDone() >= 2, 5000);
        // The one that failed shows the placeholder and says why.
        QCOMPARE(d.table()->item(1, 0)->data(Qt::UserRole).toInt(), 2);
        QVERIFY(d.table()->item(1, 0)->toolTip().contains("not readable"));
        QVERIFY(!d.table()->item(1, 0)->icon().isNull());
        QVERIFY(d.grab().save(outDir() + "/series-dialog-loading.png"));  // made, failed, loading
        QElapsedTimer clock;
        clock.start();
        d.reject();
        QVERIFY2(clock.elapsed() < 1000, "closing waited for more than the thumbnail in hand");
        const int made = calls;
        QVERIFY(made < 8);
        QTest::qWait(500);
        QCOMPARE(int(calls), made);  // nothing more after the dialog closed
    }

    // A picture of the dialog on the synthetic CT and, where ../shared/data is present, the real
    // MR series (else the synthetic MR): test-output/studio/series-dialog.png.
    void pictureOfTheDialog() {
        halo::test::TempDir t("seriespic");
        writeCtPhantom(t.sub("ct"));
        const std::string mr = std::string(HALO_SHARED_DATA) + "/dicom_series_mr";
        if (halo::test::fs::exists(mr))
            halo::test::fs::copy(mr, t.sub("mr"), halo::test::fs::copy_options::recursive);
        else
            writeMrBlob(t.sub("mr"));
        const auto series = halo::listDicomSeries(t.path().string());
        QCOMPARE(int(series.size()), 2);
        SeriesDialog d(series);
        d.show();
        QTRY_COMPARE_WITH_TIMEOUT(d.thumbnailsDone(), 2, 10000);
        for (int r = 0; r < 2; ++r) QCOMPARE(d.table()->item(r, 0)->data(Qt::UserRole).toInt(), 1);
        QApplication::processEvents();
        const QString file = outDir() + "/series-dialog.png";
        QVERIFY(d.grab().save(file));
        qInfo() << "series dialog:" << file << d.size();
    }

    // The offer of a downsampled load (openDocument, with a GPU whose 3D textures stop at 100 per
    // axis): accepted, the volume is the tooth at half its dims (rounded up), and the scene
    // records the factor, so a saved scene reopens at the size the user accepted.
    void downsampleOfferIsRecordedInTheScene() {
        const std::string tooth = std::string(HALO_SHARED_DATA) + "/tooth_ct/tooth_103x94x161_uint8.raw";
        if (!halo::test::fs::exists(tooth)) QSKIP("../shared/data absent: no tooth_ct");
        GpuLimits gpu;
        gpu.maxTextureSize = 100;
        gpu.fits = [](const std::shared_ptr<const halo::Volume>& v) { return v->dims().z <= 100; };
        OpenQuestions ask;
        int offered = 0;
        ask.acceptDownsample = [&](glm::ivec3, int factor) { return (offered = factor) > 0; };
        const LoadRunner run = [](const QString&, const std::function<Document(const Progress&)>& load, Document& out) {
            out = load([](double) { return true; });
            return true;
        };
        Document d;
        QString refusal;
        QVERIFY(openDocument(QString::fromStdString(tooth), FileKind::Volume, halo::Scene{}, ask, gpu, run, d, &refusal));
        QCOMPARE(offered, 2);
        QCOMPARE(d.volume->dims(), glm::ivec3(52, 47, 81));
        QCOMPARE(d.scene.volume.downsample, 2);
        const halo::Scene back = halo::sceneFromJson(halo::sceneToJson(d.scene), "offer.json");
        QCOMPARE(back.volume.downsample, 2);
        QCOMPARE(halo::loadSceneVolume(back.volume)->dims(), glm::ivec3(52, 47, 81));
    }
};

QTEST_MAIN(TestSeriesDialog)
#include "test_series_dialog.moc"
