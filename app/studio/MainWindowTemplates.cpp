// What a template needs that the scan lacks, said when it is applied, with the step offered: a
// label map to open for the atlas templates (their halos are limited to labels and show nothing
// without one); the focus of a focus template, placed on the structure at the view's centre, to
// move with the focus tool.
#include "MainWindow.h"

#include "HaloView.h"
#include "SceneModel.h"

#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>

#include <iostream>

#include "halo/LabelMap.h"

namespace studio {

void MainWindow::offerTemplateSteps(const QString& templateName, bool focusPlaced, const QString& kept) {
    const halo::Scene& s = model_->scene();
    // What was kept of an imported transfer function stays in every message below.
    const QString keptClause = kept.isEmpty() ? QString() : " (" + kept + ")";
    if (!kept.isEmpty()) statusBar()->showMessage(tr("Template %1: %2").arg(templateName, kept), 15000);
    bool focus = false, labelled = false;
    for (const auto& h : s.halos) {
        focus |= h.draws() && h.focus.enabled;
        labelled |= h.draws() && h.labelInfluence.enabled;
    }
    if (focus) {
        view_->setTool(HaloView::Tool::Focus);
        statusBar()->showMessage(
            (focusPlaced ? tr("%1: the focus is on the structure at the view's centre; click the image to move it.").arg(templateName)
                         : tr("%1 needs a focus: click a structure in the image to place it.").arg(templateName)) + keptClause,
            15000);
    }
    if (!labelled) return;
    QStringList notes;
    for (const auto& w : halo::labelWarnings(s, model_->labels().get())) notes << QString::fromStdString(w);
    if (notes.isEmpty()) return;
    if (model_->labels()) {  // a map without the template's labels: nothing to open, only to say
        statusBar()->showMessage(notes.join("; ") + keptClause, 15000);
        return;
    }
    const QString text = tr("The template %1 limits its halos to the labels of an atlas, and this scan has no "
                            "label map: the halos show nothing until one is opened.").arg(templateName);
    statusBar()->showMessage(text + keptClause, 15000);
    if (opt_.quietErrors || !opt_.screenshot.isEmpty()) {  // scripted: nobody to ask
        std::cerr << "halo-studio: " << text.toStdString() << "\n";
        return;
    }
    // Window-modal and opened, not exec'd: the window keeps rendering the template behind it.
    auto* box = new QMessageBox(QMessageBox::Information, tr("Template needs a label map"), text,
                                QMessageBox::NoButton, this);
    box->setObjectName("TemplateNeedsLabels");
    box->setInformativeText(notes.join("\n"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    QPushButton* open = box->addButton(tr("Open label map…"), QMessageBox::AcceptRole);
    box->addButton(tr("Not now"), QMessageBox::RejectRole);
    box->setDefaultButton(open);
    connect(box, &QMessageBox::finished, this, [this, box, open] {
        if (box->clickedButton() == open) openLabelsInteractive();
    });
    box->setWindowModality(Qt::WindowModal);
    box->open();
}

} // namespace studio
