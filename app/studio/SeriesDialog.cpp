#include "SeriesDialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cstring>
#include <exception>

namespace studio {

namespace {

enum Column { Thumbnail, Modality, Number, Description, Slices, Size, Date, Patient, Study, Columns };

/// Qt::UserRole of the thumbnail cell: 0 while loading, 1 a thumbnail, 2 a placeholder (failed).
constexpr int kStateRole = Qt::UserRole;

QImage toImage(const halo::SeriesThumbnail& t) {
    if (t.width <= 0 || t.height <= 0 || t.rgb.size() != std::size_t(t.width) * std::size_t(t.height) * 3) return {};
    QImage image(t.width, t.height, QImage::Format_RGB888);
    for (int y = 0; y < t.height; ++y)
        std::memcpy(image.scanLine(y), t.rgb.data() + std::size_t(y) * std::size_t(t.width) * 3, std::size_t(t.width) * 3);
    // Small slices are shown at the size of the others (the library never enlarges them).
    const int size = SeriesDialog::kThumbnailSize;
    if (t.width < size && t.height < size)
        image = image.scaled(size, size, Qt::KeepAspectRatio, Qt::SmoothTransformation);
    return image;
}

/// A framed square with a word or two, where a thumbnail is loading or could not be made.
QPixmap placeholder(const QString& text, const QPalette& palette) {
    const int size = SeriesDialog::kThumbnailSize;
    QPixmap pm(size, size);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(palette.color(QPalette::Mid));
    p.setBrush(palette.color(QPalette::AlternateBase));
    p.drawRoundedRect(QRectF(0.5, 0.5, size - 1, size - 1), 6, 6);
    p.setPen(palette.color(QPalette::PlaceholderText));
    p.drawText(pm.rect().adjusted(6, 6, -6, -6), Qt::AlignCenter | Qt::TextWordWrap, text);
    return pm;
}

/// The same picture in a selected row (not tinted with the selection's colour).
QIcon untinted(const QPixmap& pm) {
    QIcon icon;
    icon.addPixmap(pm, QIcon::Normal);
    icon.addPixmap(pm, QIcon::Selected);
    return icon;
}

QTableWidgetItem* cell(const QString& text, Qt::Alignment align = Qt::AlignLeft | Qt::AlignVCenter) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    item->setTextAlignment(align);
    return item;
}

QString dateText(const std::string& yyyymmdd) {
    QString date = QString::fromStdString(yyyymmdd);
    if (date.size() == 8) date = date.left(4) + "-" + date.mid(4, 2) + "-" + date.right(2);
    return date;
}

} // namespace

SeriesDialog::SeriesDialog(std::vector<halo::DicomSeriesInfo> series, QWidget* parent, Thumbnailer thumbnailer)
    : QDialog(parent), series_(std::move(series)), thumbnailer_(std::move(thumbnailer)),
      table_(new QTableWidget(int(series_.size()), Columns, this)),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)) {
    if (!thumbnailer_)
        thumbnailer_ = [](const halo::DicomSeriesInfo& s, int maxSize) { return halo::dicomSeriesThumbnail(s, maxSize); };
    setWindowTitle(tr("Open DICOM"));
    auto* label = new QLabel(tr("This folder or CD holds %1 series. Pick the one to open:").arg(series_.size()), this);
    table_->setHorizontalHeaderLabels({QString(), tr("Modality"), tr("No."), tr("Description"), tr("Slices"), tr("Size"),
                                       tr("Date"), tr("Patient"), tr("Study")});
    table_->verticalHeader()->hide();
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setIconSize(QSize(kThumbnailSize, kThumbnailSize));
    table_->setWordWrap(false);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->setDefaultSectionSize(kThumbnailSize + 8);
    const QPixmap loading = placeholder(tr("loading…"), palette());
    for (int r = 0; r < int(series_.size()); ++r) {
        const halo::DicomSeriesInfo& s = series_[std::size_t(r)];
        const QString where = tr("SeriesInstanceUID %1\nin %2").arg(QString::fromStdString(s.uid), QString::fromStdString(s.folder));
        auto* thumb = cell(QString());
        thumb->setIcon(untinted(loading));
        thumb->setData(kStateRole, 0);
        table_->setItem(r, Thumbnail, thumb);
        table_->setItem(r, Modality, cell(QString::fromStdString(s.modality)));
        table_->setItem(r, Number, cell(QString::number(s.number), Qt::AlignRight | Qt::AlignVCenter));
        table_->setItem(r, Description, cell(QString::fromStdString(s.description)));
        table_->setItem(r, Slices, cell(QString::number(s.slices), Qt::AlignRight | Qt::AlignVCenter));
        table_->setItem(r, Size, cell(tr("%1×%2").arg(s.size.x).arg(s.size.y)));
        table_->setItem(r, Date, cell(dateText(s.date)));
        table_->setItem(r, Patient, cell(QString::fromStdString(s.patient).replace('^', ' ').trimmed()));
        table_->setItem(r, Study, cell(QString::fromStdString(s.study)));
        for (int c = Modality; c < Columns; ++c) table_->item(r, c)->setToolTip(where);
    }
    table_->resizeColumnsToContents();
    for (int c : {Description, Patient, Study}) table_->setColumnWidth(c, std::min(table_->columnWidth(c), 260));
    if (!series_.empty()) table_->selectRow(0);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(label);
    layout->addWidget(table_, 1);
    layout->addWidget(buttons_);
    buttons_->button(QDialogButtonBox::Ok)->setText(tr("Open"));
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(selectedIndex() >= 0);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(table_, &QTableWidget::itemSelectionChanged, this,
            [this] { buttons_->button(QDialogButtonBox::Ok)->setEnabled(selectedIndex() >= 0); });
    connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
        table_->selectRow(row);
        accept();
    });

    // Wide enough for every column, tall enough for a few rows.
    int columns = 0;
    for (int c = 0; c < Columns; ++c) columns += table_->columnWidth(c);
    // The stretched last column keeps at least the header's default section size.
    columns += std::max(0, table_->horizontalHeader()->defaultSectionSize() - table_->columnWidth(Columns - 1));
    const int width = columns + 2 * table_->frameWidth() +
                      table_->verticalScrollBar()->sizeHint().width() + 2 * layout->contentsMargins().left() + 8;
    const int rows = std::min(int(series_.size()), 5);  // more scroll
    const int height = table_->horizontalHeader()->sizeHint().height() + rows * (kThumbnailSize + 8) +
                       2 * table_->frameWidth() + label->sizeHint().height() + buttons_->sizeHint().height() +
                       2 * layout->contentsMargins().top() + 2 * layout->spacing() + 4;
    resize(std::clamp(width, 560, 1200), std::clamp(height, 240, 760));
}

SeriesDialog::~SeriesDialog() { stopThumbnails(); }

int SeriesDialog::pick(const std::vector<halo::DicomSeriesInfo>& series, QWidget* parent) {
    SeriesDialog dialog(series, parent);
    return dialog.exec() == QDialog::Accepted ? dialog.selectedIndex() : -1;
}

int SeriesDialog::selectedIndex() const {
    const QModelIndexList rows = table_->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.front().row();
}

void SeriesDialog::showEvent(QShowEvent* event) {
    QDialog::showEvent(event);
    startThumbnails();
}

void SeriesDialog::done(int result) {
    stopThumbnails();  // the user has chosen: the rest of the thumbnails are not needed
    QDialog::done(result);
}

void SeriesDialog::startThumbnails() {
    if (started_ || series_.empty()) return;
    started_ = true;
    // One series at a time, the first (selected) first; each result goes to the GUI thread. The
    // thread only reads series_ and thumbnailer_, which do not change while it runs.
    worker_ = std::thread([this] {
        for (std::size_t i = 0; i < series_.size() && !stop_; ++i) {
            QImage image;
            QString error;
            try {
                image = toImage(thumbnailer_(series_[i], kThumbnailSize));
                if (image.isNull()) error = QStringLiteral("empty thumbnail");
            } catch (const std::exception& e) {
                error = QString::fromStdString(e.what());
            } catch (...) {
                error = QStringLiteral("unknown error");
            }
            if (stop_) break;
            QMetaObject::invokeMethod(this, [this, row = int(i), image, error] { setThumbnail(row, image, error); },
                                      Qt::QueuedConnection);
        }
    });
}

void SeriesDialog::stopThumbnails() {
    stop_ = true;
    if (worker_.joinable()) worker_.join();
}

void SeriesDialog::setThumbnail(int row, const QImage& image, const QString& error) {
    QTableWidgetItem* item = table_->item(row, Thumbnail);
    if (!item) return;
    if (error.isEmpty()) {
        item->setIcon(untinted(QPixmap::fromImage(image)));
        item->setData(kStateRole, 1);
        item->setToolTip(QString());
    } else {
        item->setIcon(untinted(placeholder(tr("no preview"), palette())));
        item->setData(kStateRole, 2);
        item->setToolTip(error);
    }
    if (++done_ == int(series_.size())) emit thumbnailsFinished();
}

} // namespace studio
