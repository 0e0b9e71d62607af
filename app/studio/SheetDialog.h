#pragma once
// File ▸ Export figure sheet…: a figure sheet (halo/FigureSheet.h) built from the current scene:
// how many panels and what each is (the scene as it is, without halos, with a template, from a
// standard view), the panel size, columns, gutter and letters, the image file and optionally the
// sheet file. Rendering is MainWindow::exportSheet's (MainWindowSheet.cpp).
#include <QDialog>
#include <QStringList>

#include <vector>

#include "halo/FigureSheet.h"

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLineEdit;
class QSpinBox;

namespace studio {

struct SheetOptions {
    QString path;       ///< the image
    QString sheetPath;  ///< also write the sheet (and the scene beside it) here; empty: not
    /// Panels without a scene: the current scene with each panel's override.
    halo::FigureSheet sheet;
};

class SheetDialog : public QDialog {
    Q_OBJECT
public:
    SheetDialog(const SheetOptions& initial, QWidget* parent = nullptr);
    SheetOptions options() const;
    /// The choices a panel offers, in the order of its list: "as is", "no halos", each
    /// built-in template, each standard view.
    static QStringList panelChoices();
    /// A panel's choice as a panel of the sheet, and back (an unknown panel reads "as is").
    static halo::SheetPanel panelFor(int choice);
    static int choiceFor(const halo::SheetPanel& p);
    void setPanelCount(int n);
    QComboBox* panelCombo(int i) const { return panels_[std::size_t(i)]; }

private:
    QLineEdit *path_, *sheetPath_;
    QCheckBox* writeSheet_;
    QSpinBox *count_, *columns_, *width_, *height_, *gutter_;
    QComboBox* letters_;
    QFormLayout* panelForm_;
    std::vector<QComboBox*> panels_;
    halo::FigureSheet initial_;
};

} // namespace studio
