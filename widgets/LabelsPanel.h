#pragma once
// Dock content: the labels of the scene's label map. One row a label: its colour and name, its
// value, whether it shows, whether it is drawn solid in its own colour, whether it has a callout
// (its name beside the figure with a leader to its visible surface, Callouts.h), and one column a halo
// (the halo's name as the header): ticked, the label feeds that halo (its label influence). A
// search field filters the rows (AAL has 116); the tint mixes every label's table colour into
// the transfer function's. Every change is one undo step; styles and influences name labels by
// name, so they carry over to another case segmented with the same atlas.
#include <QWidget>

class QColor;
class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace halo { struct LabelEntry; }

namespace studio {

class DragField;
class SceneModel;

class LabelsPanel : public QWidget {
    Q_OBJECT
public:
    explicit LabelsPanel(SceneModel* model, QWidget* parent = nullptr);

    /// Column of halo j in the list.
    static int haloColumn(int j) { return kFirstHaloColumn + j; }
    enum Column { kName = 0, kValue = 1, kShow = 2, kSolid = 3, kCallout = 4, kFirstHaloColumn = 5 };
    QTreeWidget* list() const { return list_; }
    /// Shows only the labels whose name contains `text` (case-insensitive) or whose value is it.
    void setFilter(const QString& text);
    /// Recolours the label of row `row` (one undo step); an invalid colour gives it back the
    /// transfer function's colour. A double-click on a label's name, or its context menu, asks.
    void recolor(int row, const QColor& color);

signals:
    /// "Open…": the user wants to load a label map (the main window asks for the file).
    void openRequested();

private:
    void rebuild();
    void refreshChecks();
    void itemChanged(QTreeWidgetItem* item, int column);
    /// Adds a callout of the label, anchored from the current view where it shows, or removes it.
    void toggleCallout(const halo::LabelEntry& e, bool on);

    SceneModel* model_;
    QLabel* file_;
    QPushButton* open_;
    QPushButton* clear_;
    QLineEdit* search_;
    DragField* tint_;
    QTreeWidget* list_;
    bool updating_ = false;
};

} // namespace studio
