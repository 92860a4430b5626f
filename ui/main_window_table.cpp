// The window's Table menu beyond files: whole-table operations, the class editor and
// its consequences for the palette and keys, and the CDT mode switch.
#include <QAction>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>

#include "dialogs/class_editor_dialog.h"
#include "document/editor_document.h"
#include "main_window.h"
#include "panels/class_palette.h"
#include "tools/brush_state.h"

namespace studio {

void MainWindow::runTableOperation(const QString& what, int (EditorDocument::*operation)(int)) {
  // The brush's class; of an ambiguous set, its first member.
  const ctab::ClassBits classes = brush_->classes();
  int bit = 0;
  while (bit < ctab::kMaxClasses && !(classes & (1u << bit)))
    ++bit;
  if (bit >= document_->classes().size()) return;
  const int n = (document_->*operation)(bit);
  statusBar()->showMessage(
      tr("%1 %2: %n cell(s) changed", "", n)
          .arg(what, QString::fromStdString(document_->classes().describe(1u << bit))),
      6000);
}

void MainWindow::classesChanged() {
  const ctab::ClassSet& classes = document_->classes();
  palette_->setClasses(classes);
  imageArea_->setClasses(&classes);
  // Keys 1-8 name the class they paint with, and only the classes there are.
  for (int bit = 0; bit < a_.classes.size(); ++bit) {
    QAction* act = a_.classes[bit];
    const bool present = bit < classes.size();
    const QString name = present ? QString::fromStdString(classes.at(bit).name) : QString();
    act->setEnabled(present);
    act->setText(present ? tr("Class &%1: %2").arg(bit + 1).arg(name)
                         : tr("Class %1").arg(bit + 1));
    act->setToolTip(present ? tr("Paint with %1  (%2)").arg(name).arg(bit + 1)
                            : tr("No class %1: add one in Table > Classes").arg(bit + 1));
  }
  if (!(brush_->classes() & classes.validBits()) && classes.size() > 0) brush_->setClasses(1);
}

void MainWindow::followClassEdit(const ctab::ClassMapping& mapping) {
  // The brush keeps painting the same classes wherever their bits moved.
  const ctab::ClassBits moved = ctab::remapBits(brush_->classes(), mapping);
  brush_->setClasses(moved ? moved : ctab::ClassBits(1));
}

ClassEditorDialog* MainWindow::openClassEditor() {
  if (!classEditor_) classEditor_ = new ClassEditorDialog(document_, this);
  classEditor_->show();
  classEditor_->raise();
  classEditor_->activateWindow();
  return classEditor_;
}

void MainWindow::setCdtMode(bool on) {
  if (on == document_->isCdtMode()) return;
  if (!on) {
    document_->leaveCdtMode();
    statusBar()->showMessage(tr("Free painting: the rectangles' cells stay as they are"), 6000);
    return;
  }
  // Converted once: the count asked about is the step taken.
  EditorDocument::CdtConversion conversion = document_->cdtConversion();
  const int changes = static_cast<int>(conversion.changes.size());
  if (changes > 0) {
    // fromTable covers every class's cells of a level with one rectangle: it can
    // only add cells, and the user should know how many before it happens.
    QMessageBox box(
        QMessageBox::Question, tr("Switch to CDT mode"),
        tr("A Colour Detection Table holds one rectangle per class and Y level. Covering "
           "this table's cells with rectangles adds the class to %1 more cell(s); no cell "
           "loses one. Undo switches back.")
            .arg(QLocale().toString(changes)),
        QMessageBox::Ok | QMessageBox::Cancel, this);
    box.setObjectName("cdtConvertBox");
    box.button(QMessageBox::Ok)->setText(tr("Convert"));
    if (box.exec() != QMessageBox::Ok) {
      a_.cdtMode->setChecked(false);
      return;
    }
  }
  const int n = document_->enterCdtMode(std::move(conversion));
  statusBar()->showMessage(tr("CDT mode: %n cell(s) changed by the conversion", "", n), 6000);
}

void MainWindow::cdtModeChanged(bool cdtMode) {
  a_.cdtMode->setChecked(cdtMode);
  updateFreeCellActions();
  modeLabel_->setVisible(cdtMode);
  updateTitle();
}

void MainWindow::updateFreeCellActions() {
  // Growing, shrinking and copying work on free cells; a CDT edits rectangles. Greyed
  // out in CDT mode, with the reason where the tip was (a copy refused only after its
  // dialog, issue 19).
  const bool cdtMode = document_->isCdtMode();
  const QString why = tr("Needs free painting: leave CDT mode first (Table > CDT Mode, Ctrl+Shift+D)");
  QList<QAction*> actions = {a_.growClass, a_.shrinkClass, a_.copyClasses};
  if (copyFromTableMenu_) actions << copyFromTableMenu_->menuAction();
  for (QAction* act : actions) {
    if (!act->property("freeTip").isValid()) act->setProperty("freeTip", act->toolTip());
    act->setToolTip(cdtMode ? why : act->property("freeTip").toString());
  }
  for (QAction* act : {a_.growClass, a_.shrinkClass, a_.copyClasses})
    act->setEnabled(!cdtMode);
  if (copyFromTableMenu_)
    copyFromTableMenu_->setEnabled(!cdtMode && !copyFromTableMenu_->isEmpty());
}

}  // namespace studio
