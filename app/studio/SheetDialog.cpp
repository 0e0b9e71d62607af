#include "SheetDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>

#include <algorithm>

#include "halo/Image.h"
#include "halo/SceneIO.h"

namespace studio {

namespace {

const char* kViews[] = {"anterior", "posterior", "left", "right", "superior", "inferior"};

// The built-in templates, read once: the list a panel's combo box offers after "no halos".
const std::vector<std::string>& templates() {
    static const std::vector<std::string> names = halo::builtinPresetNames();
    return names;
}

} // namespace

QStringList SheetDialog::panelChoices() {
    QStringList l{tr("As it is"), tr("No halos")};
    for (const auto& n : templates()) l << tr("Template: %1").arg(QString::fromStdString(n));
    for (const char* v : kViews) l << tr("View: %1").arg(v);
    return l;
}

halo::SheetPanel SheetDialog::panelFor(int choice) {
    halo::SheetPanel p;
    const int nt = int(templates().size());
    if (choice == 1) p.noHalos = true;
    else if (choice >= 2 && choice < 2 + nt) p.preset = templates()[std::size_t(choice - 2)];
    else if (choice >= 2 + nt && choice < 2 + nt + 6) p.view = kViews[choice - 2 - nt];
    return p;
}

int SheetDialog::choiceFor(const halo::SheetPanel& p) {
    for (int i = 0; i < 2 + int(templates().size()) + 6; ++i)
        if (panelFor(i) == p) return i;
    return 0;
}

SheetDialog::SheetDialog(const SheetOptions& o, QWidget* parent)
    : QDialog(parent), path_(new QLineEdit(o.path, this)), sheetPath_(new QLineEdit(o.sheetPath, this)),
      writeSheet_(new QCheckBox(tr("Also save the sheet (and the scene beside it) for halo-render --sheet"), this)),
      count_(new QSpinBox(this)), columns_(new QSpinBox(this)), width_(new QSpinBox(this)), height_(new QSpinBox(this)),
      gutter_(new QSpinBox(this)), letters_(new QComboBox(this)), panelForm_(new QFormLayout), initial_(o.sheet) {
    setWindowTitle(tr("Export figure sheet"));
    count_->setRange(2, halo::kMaxSheetPanels);
    columns_->setRange(0, halo::kMaxSheetPanels);
    columns_->setSpecialValueText(tr("all in one row"));
    columns_->setValue(o.sheet.columns);
    for (QSpinBox* s : {width_, height_}) {
        s->setRange(16, halo::kMaxSheetPanelSide);
        s->setSuffix(tr(" px"));
    }
    width_->setValue(o.sheet.panelWidth);
    height_->setValue(o.sheet.panelHeight);
    gutter_->setRange(0, 1024);
    gutter_->setSuffix(tr(" px"));
    gutter_->setValue(o.sheet.gutter);
    letters_->addItems({tr("(a), (b), …"), tr("a, b, …"), tr("A, B, …"), tr("No letters")});
    letters_->setCurrentIndex(o.sheet.letters ? int(o.sheet.letterStyle) : 3);
    writeSheet_->setChecked(!o.sheetPath.isEmpty());
    if (sheetPath_->text().isEmpty()) sheetPath_->setText(QString(o.path).replace(QRegularExpression("\\.[^./]*$"), "") + "-sheet.json");
    sheetPath_->setEnabled(writeSheet_->isChecked());

    auto* browse = new QPushButton(tr("Browse…"), this);
    auto* row = new QHBoxLayout;
    row->addWidget(path_, 1);
    row->addWidget(browse);
    auto* size = new QHBoxLayout;
    size->addWidget(width_);
    size->addWidget(height_);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Image"), row);
    form->addRow(tr("Panels"), count_);
    form->addRow(panelForm_);
    form->addRow(tr("Panel size"), size);
    form->addRow(tr("Columns"), columns_);
    form->addRow(tr("Gutter"), gutter_);
    form->addRow(tr("Letters"), letters_);
    form->addRow(writeSheet_);
    form->addRow(tr("Sheet file"), sheetPath_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    form->addRow(buttons);
    setPanelCount(std::max(2, int(o.sheet.panels.size())));
    connect(count_, &QSpinBox::valueChanged, this, &SheetDialog::setPanelCount);
    connect(writeSheet_, &QCheckBox::toggled, sheetPath_, &QWidget::setEnabled);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        if (!halo::isSupportedImageExtension(path_->text().toStdString())) {
            QMessageBox::warning(this, windowTitle(), tr("Name the image with .png, .tif, .exr or .jpg."));
            return;
        }
        if (writeSheet_->isChecked() && !sheetPath_->text().endsWith(".json")) {
            QMessageBox::warning(this, windowTitle(), tr("Name the sheet file with .json."));
            return;
        }
        accept();
    });
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString p = QFileDialog::getSaveFileName(this, windowTitle(), path_->text(),
                                                       tr("PNG (*.png);;TIFF (*.tif *.tiff);;OpenEXR (*.exr);;JPEG (*.jpg *.jpeg)"));
        if (!p.isEmpty()) path_->setText(p);
    });
}

void SheetDialog::setPanelCount(int n) {
    n = std::clamp(n, 2, halo::kMaxSheetPanels);
    if (count_->value() != n) count_->setValue(n);  // comes back here through valueChanged
    const QStringList choices = panelChoices();
    while (int(panels_.size()) < n) {
        const std::size_t i = panels_.size();
        auto* c = new QComboBox(this);
        c->addItems(choices);
        // A new panel: what it was last time, else (a) without halos, (b) as it is, then views.
        const int def = i == 0 ? 1 : i == 1 ? 0 : 2 + int(templates().size()) + 2 + int(i - 2) % 4;
        c->setCurrentIndex(i < initial_.panels.size() ? choiceFor(initial_.panels[i]) : def);
        panelForm_->addRow(QString::fromStdString(halo::panelLetter(int(i), halo::LetterStyle::Parenthesised)), c);
        panels_.push_back(c);
    }
    while (int(panels_.size()) > n) {
        panelForm_->removeRow(int(panels_.size()) - 1);  // deletes the combo box and its label
        panels_.pop_back();
    }
}

SheetOptions SheetDialog::options() const {
    SheetOptions o;
    o.path = path_->text();
    o.sheetPath = writeSheet_->isChecked() ? sheetPath_->text() : QString();
    halo::FigureSheet& s = o.sheet;
    for (QComboBox* c : panels_) s.panels.push_back(panelFor(c->currentIndex()));
    s.columns = columns_->value();
    s.panelWidth = width_->value();
    s.panelHeight = height_->value();
    s.gutter = gutter_->value();
    s.letters = letters_->currentIndex() < 3;
    s.letterStyle = halo::LetterStyle(std::min(letters_->currentIndex(), 2));
    s.background = initial_.background;
    return o;
}

} // namespace studio
