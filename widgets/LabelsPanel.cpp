#include "LabelsPanel.h"

#include "DragField.h"
#include "SceneModel.h"

#include "halo/Callouts.h"
#include "halo/Error.h"

#include <QColorDialog>
#include <QHBoxLayout>
#include <QMenu>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace studio {

namespace {

constexpr double kSolidOpacity = 0.9;  // what "Solid" sets (LabelStyle::solid)

// The scene's style for label entry e, or null.
const halo::LabelStyle* styleOf(const halo::Scene& s, const halo::LabelEntry& e) {
    for (const auto& st : s.labels.styles)
        if (st.name == e.name || (st.name.empty() && st.value == e.value)) return &st;
    return nullptr;
}

// The style for e in `s`, made when missing (by name, so it carries over to another case).
halo::LabelStyle& styleFor(halo::Scene& s, const halo::LabelEntry& e) {
    for (auto& st : s.labels.styles)
        if (st.name == e.name || (st.name.empty() && st.value == e.value)) return st;
    halo::LabelStyle st;
    st.name = e.name;
    st.value = e.value;
    s.labels.styles.push_back(st);
    return s.labels.styles.back();
}

// Drops styles that change nothing.
void pruneStyles(halo::Scene& s) {
    auto& v = s.labels.styles;
    v.erase(std::remove_if(v.begin(), v.end(), [](const halo::LabelStyle& st) {
                return st.visible && st.opacity == 1.0 && st.solid == 0.0 && !st.recolor;
            }), v.end());
}

const halo::Callout* calloutOf(const halo::Scene& s, const halo::LabelEntry& e) {
    for (const auto& c : s.annotations.callouts)
        if (c.value == e.value || (c.value == 0 && c.name == e.name)) return &c;
    return nullptr;
}

bool feeds(const halo::HaloParams& h, const halo::LabelEntry& e) {
    if (!h.labelInfluence.enabled) return false;
    for (const auto& w : h.labelInfluence.labels)
        if ((w.name == e.name || (w.name.empty() && w.value == e.value)) && w.weight > 0) return true;
    return false;
}

QIcon swatch(const glm::dvec3& c) {
    QPixmap p(12, 12);
    p.fill(QColor::fromRgbF(float(c.r), float(c.g), float(c.b)));
    return QIcon(p);
}

} // namespace

LabelsPanel::LabelsPanel(SceneModel* model, QWidget* parent) : QWidget(parent), model_(model) {
    auto* lay = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    file_ = new QLabel;
    file_->setWordWrap(true);
    open_ = new QPushButton(tr("Open…"));
    open_->setToolTip(tr("Load a label map on the scan's grid (NIfTI, NRRD, Slicer .seg.nrrd) or a DICOM SEG of the scan"));
    clear_ = new QPushButton(tr("Remove"));
    clear_->setToolTip(tr("Stop using the label map (undoable)"));
    top->addWidget(file_, 1);
    top->addWidget(open_);
    top->addWidget(clear_);
    lay->addLayout(top);
    search_ = new QLineEdit;
    search_->setPlaceholderText(tr("Search labels by name or value"));
    search_->setClearButtonEnabled(true);
    lay->addWidget(search_);
    tint_ = new DragField(tr("Tint with label colours"), 0, 1, 2);
    tint_->setStep(0.005);
    lay->addWidget(tint_);
    list_ = new QTreeWidget;
    list_->setRootIsDecorated(false);
    list_->setUniformRowHeights(true);
    list_->setSortingEnabled(false);
    lay->addWidget(list_, 1);

    connect(open_, &QPushButton::clicked, this, &LabelsPanel::openRequested);
    connect(clear_, &QPushButton::clicked, this, [this] {
        model_->edit(tr("Remove label map"), [](halo::Scene& s) {
            s.labels.path.clear();
            s.labels.tables.clear();
        });
    });
    connect(search_, &QLineEdit::textChanged, this, &LabelsPanel::setFilter);
    connect(tint_, &DragField::interactionStarted, model_, &SceneModel::beginInteraction);
    connect(tint_, &DragField::interactionFinished, model_, &SceneModel::endInteraction);
    connect(tint_, &DragField::valueEdited, this, [this](double v) {
        model_->edit(tr("Label tint"), [v](halo::Scene& s) { s.labels.tint = v; }, /*mergeKey=*/0x4c54);
    });
    connect(list_, &QTreeWidget::itemChanged, this, &LabelsPanel::itemChanged);
    connect(list_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* it, int column) {
        if (column != kName) return;
        const QColor c = QColorDialog::getColor(it->icon(kName).pixmap(12).toImage().pixelColor(6, 6), this,
                                                tr("Colour of %1").arg(it->text(kName)));
        if (c.isValid()) recolor(list_->indexOfTopLevelItem(it), c);
    });
    list_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(list_, &QWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
        QTreeWidgetItem* it = list_->itemAt(pos);
        if (!it) return;
        const int row = list_->indexOfTopLevelItem(it);
        QMenu menu(this);
        menu.addAction(tr("Recolour %1…").arg(it->text(kName)), this, [this, it, row] {
            const QColor c = QColorDialog::getColor(Qt::white, this, tr("Colour of %1").arg(it->text(kName)));
            if (c.isValid()) recolor(row, c);
        });
        menu.addAction(tr("Transfer function's colour"), this, [this, row] { recolor(row, QColor()); });
        menu.exec(list_->viewport()->mapToGlobal(pos));
    });
    connect(model_, &SceneModel::labelsChanged, this, &LabelsPanel::rebuild);
    connect(model_, &SceneModel::sceneChanged, this, &LabelsPanel::rebuild);
    rebuild();
}

void LabelsPanel::rebuild() {
    const halo::LabelMap* map = model_->activeLabels();
    const halo::Scene& s = model_->scene();
    tint_->setValue(s.labels.tint);
    tint_->setEnabled(map != nullptr);
    search_->setEnabled(map != nullptr);
    clear_->setEnabled(!s.labels.path.empty());
    file_->setText(map ? tr("%1 — %2 labels").arg(QString::fromStdString(map->path).section('/', -1))
                             .arg(map->entries.size() - 1)
                       : s.labels.path.empty() ? tr("No label map. Open one that lies on the scan's grid.")
                                               : tr("%1 is not loaded").arg(QString::fromStdString(s.labels.path)));
    QStringList headers{tr("Label"), tr("Value"), tr("Show"), tr("Solid"), tr("Callout")};
    for (const auto& h : s.halos) headers << QString::fromStdString(h.name);
    // Rebuild the rows only when the map or the halos' names change; else update the checks.
    const bool same = list_->columnCount() == headers.size() && list_->topLevelItemCount() ==
                      (map ? int(map->entries.size()) : 0) && list_->property("map").value<quintptr>() == quintptr(map);
    bool sameHeaders = same;
    for (int c = 0; sameHeaders && c < headers.size(); ++c) sameHeaders = list_->headerItem()->text(c) == headers[c];
    if (sameHeaders) {
        refreshChecks();
        return;
    }
    updating_ = true;
    list_->clear();
    list_->setColumnCount(int(headers.size()));
    list_->setHeaderLabels(headers);
    list_->setProperty("map", QVariant::fromValue(quintptr(map)));
    if (map) {
        QList<QTreeWidgetItem*> items;
        for (std::size_t i = 0; i < map->entries.size(); ++i) {
            const halo::LabelEntry& e = map->entries[i];
            auto* it = new QTreeWidgetItem;
            it->setText(kName, QString::fromStdString(e.name));
            it->setIcon(kName, swatch(e.color));
            it->setText(kValue, QString::number(e.value));
            it->setData(kName, Qt::UserRole, int(i));
            it->setToolTip(kName, tr("%1 voxels").arg(i < map->voxelCounts.size() ? qulonglong(map->voxelCounts[i]) : 0));
            it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
            items << it;
        }
        list_->addTopLevelItems(items);
    }
    list_->header()->setSectionResizeMode(kName, QHeaderView::Stretch);
    for (int c = 1; c < list_->columnCount(); ++c) list_->header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    updating_ = false;
    refreshChecks();
    setFilter(search_->text());
}

void LabelsPanel::refreshChecks() {
    const halo::LabelMap* map = model_->activeLabels();
    if (!map) return;
    const halo::Scene& s = model_->scene();
    updating_ = true;
    for (int r = 0; r < list_->topLevelItemCount(); ++r) {
        QTreeWidgetItem* it = list_->topLevelItem(r);
        const halo::LabelEntry& e = map->entries[std::size_t(it->data(kName, Qt::UserRole).toInt())];
        const halo::LabelStyle* st = styleOf(s, e);
        it->setCheckState(kShow, !st || st->visible ? Qt::Checked : Qt::Unchecked);
        it->setCheckState(kSolid, st && st->solid > 0 ? Qt::Checked : Qt::Unchecked);
        const halo::Callout* co = calloutOf(s, e);
        it->setCheckState(kCallout, co ? Qt::Checked : Qt::Unchecked);
        it->setToolTip(kCallout, !co ? tr("Name this label beside the figure, with a leader line to it")
                                 : co->anchored ? tr("Anchored on its surface as seen in the current view")
                                                : tr("Does not show in this view: anchored when the figure is rendered and it shows"));
        it->setIcon(kName, swatch(st && st->recolor ? st->color : e.color));
        for (std::size_t j = 0; j < s.halos.size(); ++j)
            it->setCheckState(haloColumn(int(j)), feeds(s.halos[j], e) ? Qt::Checked : Qt::Unchecked);
    }
    updating_ = false;
}

void LabelsPanel::setFilter(const QString& text) {
    const QString t = text.trimmed();
    for (int r = 0; r < list_->topLevelItemCount(); ++r) {
        QTreeWidgetItem* it = list_->topLevelItem(r);
        const bool match = t.isEmpty() || it->text(kName).contains(t, Qt::CaseInsensitive) || it->text(kValue) == t;
        it->setHidden(!match);
    }
}

void LabelsPanel::recolor(int row, const QColor& c) {
    const halo::LabelMap* map = model_->activeLabels();
    QTreeWidgetItem* it = list_->topLevelItem(row);
    if (!map || !it) return;
    const halo::LabelEntry e = map->entries[std::size_t(it->data(kName, Qt::UserRole).toInt())];
    model_->edit(tr("Recolour %1").arg(QString::fromStdString(e.name)), [&](halo::Scene& s) {
        halo::LabelStyle& st = styleFor(s, e);
        st.recolor = c.isValid();
        if (c.isValid()) st.color = {c.redF(), c.greenF(), c.blueF()};
        pruneStyles(s);
    });
}

void LabelsPanel::toggleCallout(const halo::LabelEntry& e, bool on) {
    const QString name = QString::fromStdString(e.name);
    if (!on) {
        model_->edit(tr("Remove callout %1").arg(name), [&](halo::Scene& s) {
            auto& v = s.annotations.callouts;
            v.erase(std::remove_if(v.begin(), v.end(), [&](const halo::Callout& c) {
                        return c.value == e.value || (c.value == 0 && c.name == e.name);
                    }), v.end());
        });
        return;
    }
    // The anchor from the current camera at the figure's aspect, found before the edit so that
    // undo and redo replay the same point.
    halo::Scene probe = model_->scene();
    probe.annotations.callouts = {halo::Callout{e.name, e.value}};
    const halo::LabelMap* map = model_->activeLabels();
    if (model_->volume() && map) {
        std::vector<std::string> notes;
        try {
            halo::placeCalloutAnchors(probe, *model_->volume(), *map, probe.width, probe.height, notes);
        } catch (const halo::Error&) {
            // Left unanchored: a render places it.
        }
    }
    const halo::Callout c = probe.annotations.callouts[0];
    model_->edit(tr("Callout %1").arg(name), [&](halo::Scene& s) { s.annotations.callouts.push_back(c); });
}

void LabelsPanel::itemChanged(QTreeWidgetItem* it, int column) {
    const halo::LabelMap* map = model_->activeLabels();
    if (updating_ || !map || column < kShow) return;
    const halo::LabelEntry e = map->entries[std::size_t(it->data(kName, Qt::UserRole).toInt())];
    const bool on = it->checkState(column) == Qt::Checked;
    const QString name = QString::fromStdString(e.name);
    if (column == kShow) {
        model_->edit(on ? tr("Show %1").arg(name) : tr("Hide %1").arg(name), [&](halo::Scene& s) {
            styleFor(s, e).visible = on;
            pruneStyles(s);
        });
    } else if (column == kCallout) {
        toggleCallout(e, on);
    } else if (column == kSolid) {
        model_->edit(on ? tr("Solid %1").arg(name) : tr("Not solid %1").arg(name), [&](halo::Scene& s) {
            halo::LabelStyle& st = styleFor(s, e);
            st.solid = on ? kSolidOpacity : 0.0;
            st.recolor = on;
            st.color = e.color;
            pruneStyles(s);
        });
    } else {
        const int j = column - kFirstHaloColumn;
        model_->editHalo(j, on ? tr("%1 feeds a halo").arg(name) : tr("%1 no longer feeds a halo").arg(name),
                         [&](halo::HaloParams& h) {
            auto& ws = h.labelInfluence.labels;
            ws.erase(std::remove_if(ws.begin(), ws.end(), [&](const halo::LabelWeight& w) {
                         return w.name == e.name || (w.name.empty() && w.value == e.value);
                     }), ws.end());
            if (on) ws.push_back({e.name, e.value, 1.0});
            h.labelInfluence.enabled = !ws.empty();
        });
    }
}

} // namespace studio
