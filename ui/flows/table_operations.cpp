#include "flows/table_operations.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>

#include "actions/editor_actions.h"
#include "ctab/table_io.h"
#include "dialogs/class_editor_dialog.h"
#include "dialogs/copy_classes_dialog.h"
#include "document/editor_document.h"
#include "flows/document_files.h"
#include "flows/notifier.h"
#include "preview/comparison_preview.h"
#include "tools/brush_state.h"

namespace studio {

TableOperations::TableOperations(EditorDocument* document, BrushState* brush,
                                 ComparisonPreview* comparison, DocumentFiles* files,
                                 Notifier* notifier, QObject* parent)
    : QObject(parent),
      document_(document),
      brush_(brush),
      comparison_(comparison),
      files_(files),
      notifier_(notifier) {
  connect(document_, &EditorDocument::cdtModeChanged, this, &TableOperations::updateFreeCellActions);
}

void TableOperations::bindActions(const EditorActions& a, QMenu* copyFromTable) {
  actions_ = &a;
  copyFromTable_ = copyFromTable;
  connect(a.growClass, &QAction::triggered, this,
          [this] { runOnBrushClass(tr("Grew"), &EditorDocument::growClass); });
  connect(a.shrinkClass, &QAction::triggered, this,
          [this] { runOnBrushClass(tr("Shrank"), &EditorDocument::shrinkClass); });
  connect(a.clearClass, &QAction::triggered, this,
          [this] { runOnBrushClass(tr("Cleared"), &EditorDocument::clearClass); });
  connect(a.clearAll, &QAction::triggered, this, [this] {
    const int n = document_->clearAll();
    notifier_->say(tr("Cleared all: %n cell(s) changed", "", n), 6000);
  });
  connect(a.copyClasses, &QAction::triggered, this, &TableOperations::copyClassesFromFile);
  connect(a.compare, &QAction::triggered, this, &TableOperations::compareWithFile);
  connect(a.endCompare, &QAction::triggered, comparison_, &ComparisonPreview::clear);
  connect(comparison_, &ComparisonPreview::changed, this,
          [this] { actions_->endCompare->setEnabled(comparison_->active()); });
  connect(a.editClasses, &QAction::triggered, this, [this] { openClassEditor(); });
  connect(a.cdtMode, &QAction::triggered, this, [this](bool on) { setCdtMode(on); });
  connect(document_, &EditorDocument::cdtModeChanged, a.cdtMode, &QAction::setChecked);
  a.cdtMode->setChecked(document_->isCdtMode());
  updateFreeCellActions();
}

void TableOperations::runOnBrushClass(const QString& what, int (EditorDocument::*operation)(int)) {
  // The brush's class; of an ambiguous set, its first member.
  const ctab::ClassBits classes = brush_->classes();
  int bit = 0;
  while (bit < ctab::kMaxClasses && !(classes & (1u << bit)))
    ++bit;
  if (bit >= document_->classes().size()) return;
  const int n = (document_->*operation)(bit);
  notifier_->say(tr("%1 %2: %n cell(s) changed", "", n)
                     .arg(what, QString::fromStdString(document_->classes().describe(1u << bit))),
                 6000);
}

std::optional<TableOperations::NamedTable> TableOperations::askForTable(const QString& title) {
  const QString path = QFileDialog::getOpenFileName(notifier_->window(), title,
                                                    files_->startFolder(),
                                                    tr("Colour tables (*.ctab *.c64 *.cdt)"));
  if (path.isEmpty()) return std::nullopt;
  auto table = ctab::loadTable(path.toStdString());
  if (!table) {
    notifier_->error(QString::fromStdString(table.error().message));
    return std::nullopt;
  }
  return NamedTable{std::move(table.value()), QFileInfo(path).fileName()};
}

void TableOperations::copyClassesFromFile() {
  if (auto source = askForTable(tr("Copy classes from"))) copyClassesFrom(source->table, source->name);
}

void TableOperations::copyClassesFromTable(int index) {
  copyClassesFrom(document_->tableContent(index), tr("table %1").arg(document_->tableName(index)));
}

void TableOperations::copyClassesFrom(const ctab::TableDocument& source, const QString& name) {
  const auto shared = ctab::sharedClassNames(document_->classes(), source.classes);
  if (shared.empty()) {
    notifier_->error(tr("%1 has no class of this table's names").arg(name));
    return;
  }
  CopyClassesDialog dialog(name, shared, notifier_->window());
  if (dialog.exec() != QDialog::Accepted || dialog.chosen().empty()) return;
  auto changed = document_->copyClassesFrom(source, name, dialog.chosen(), dialog.mode());
  if (!changed) {
    notifier_->error(QString::fromStdString(changed.error().message));
    return;
  }
  notifier_->say(tr("Copied from %1: %n cell(s) changed", "", changed.value()).arg(name), 6000);
}

void TableOperations::compareWithFile() {
  auto other = askForTable(tr("Compare with"));
  if (!other) return;
  comparison_->compareWith(other->table, other->name);
  showComparison(other->name);
}

void TableOperations::compareWithTable(int index) {
  const QString name = tr("table %1").arg(document_->tableName(index));
  comparison_->compareWith(document_->tableContent(index), name, document_->tableId(index));
  showComparison(name);
}

void TableOperations::showComparison(const QString& name) {
  QMessageBox box(QMessageBox::Information, tr("Compared with %1").arg(name),
                  comparison_->summary(), QMessageBox::Ok, notifier_->window());
  box.setObjectName("comparisonBox");
  box.setInformativeText(
      comparison_->legend() + "\n\n" +
      tr("Differing cells are outlined in magenta in the colour space, and the frame's "
         "pixels whose class would change are tinted and outlined in magenta. Each table "
         "keeps its own comparison."));
  box.exec();
}

ClassEditorDialog* TableOperations::openClassEditor() {
  if (!classEditor_) classEditor_ = new ClassEditorDialog(document_, notifier_->window());
  classEditor_->show();
  classEditor_->raise();
  classEditor_->activateWindow();
  return classEditor_;
}

void TableOperations::setCdtMode(bool on) {
  if (on == document_->isCdtMode()) return;
  if (!on) {
    document_->leaveCdtMode();
    notifier_->say(tr("Free painting: the rectangles' cells stay as they are"), 6000);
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
        QMessageBox::Ok | QMessageBox::Cancel, notifier_->window());
    box.setObjectName("cdtConvertBox");
    box.button(QMessageBox::Ok)->setText(tr("Convert"));
    if (box.exec() != QMessageBox::Ok) {
      if (actions_) actions_->cdtMode->setChecked(false);
      return;
    }
  }
  const int n = document_->enterCdtMode(std::move(conversion));
  notifier_->say(tr("CDT mode: %n cell(s) changed by the conversion", "", n), 6000);
}

void TableOperations::updateFreeCellActions() {
  if (!actions_) return;
  // Growing, shrinking and copying work on free cells; a CDT edits rectangles. Greyed
  // out in CDT mode, with the reason where the tip was (a copy refused only after its
  // dialog, issue 19).
  const bool cdtMode = document_->isCdtMode();
  const QString why =
      tr("Needs free painting: leave CDT mode first (Table > CDT Mode, Ctrl+Shift+D)");
  QList<QAction*> free = {actions_->growClass, actions_->shrinkClass, actions_->copyClasses};
  QList<QAction*> withTips = free;
  if (copyFromTable_) withTips << copyFromTable_->menuAction();
  for (QAction* act : withTips) {
    if (!act->property("freeTip").isValid()) act->setProperty("freeTip", act->toolTip());
    act->setToolTip(cdtMode ? why : act->property("freeTip").toString());
  }
  for (QAction* act : free)
    act->setEnabled(!cdtMode);
  if (copyFromTable_) copyFromTable_->setEnabled(!cdtMode && !copyFromTable_->isEmpty());
}

}  // namespace studio
