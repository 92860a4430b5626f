// The document's tables as tabs above the frame: adding, renaming and removing them,
// each keeping its own frames (and, in the document, its own history), copying
// classes between tables and comparing two of them.
#include <QAction>
#include <QApplication>
#include <QCryptographicHash>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabBar>
#include <QVBoxLayout>

#include "dialogs/copy_classes_dialog.h"
#include "dialogs/table_name_dialog.h"
#include "document/editor_document.h"
#include "main_window.h"
#include "preview/comparison_preview.h"
#include "views/image_canvas.h"

namespace studio {

void MainWindow::createTableTabs() {
  tableTabs_ = new QTabBar(this);
  tableTabs_->setObjectName("tableTabs");
  tableTabs_->setDocumentMode(true);
  tableTabs_->setExpanding(false);
  tableTabs_->setDrawBase(false);
  tableTabs_->setContextMenuPolicy(Qt::CustomContextMenu);
  tableTabs_->setToolTip(
      tr("The document's tables (e.g. one per camera): each keeps its own frames and "
         "undo history. Double-click to rename."));
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(tableTabs_);
  layout->addWidget(imageArea_, 1);
  setCentralWidget(central);

  connect(tableTabs_, &QTabBar::currentChanged, this, [this](int index) {
    if (index >= 0) document_->setCurrentTable(index);
  });
  connect(tableTabs_, &QTabBar::tabBarDoubleClicked, this, [this](int index) {
    if (index >= 0) renameTableDialog(index);
  });
  connect(tableTabs_, &QTabBar::customContextMenuRequested, this, [this](QPoint at) {
    const int index = tableTabs_->tabAt(at);
    if (index < 0) return;
    QMenu menu(this);
    menu.addAction(tr("Rename..."), this, [this, index] { renameTableDialog(index); });
    menu.addAction(a_.addTable);
    menu.addAction(a_.duplicateTable);
    menu.addAction(tr("Remove"), this, [this, index] { removeTableDialog(index); })
        ->setEnabled(document_->tableCount() > 1);
    menu.exec(tableTabs_->mapToGlobal(at));
  });
  connect(document_, &EditorDocument::tablesChanged, this, &MainWindow::rebuildTableTabs);
  connect(document_, &EditorDocument::currentTableChanged, this, &MainWindow::showCurrentTable);
  connect(document_, &EditorDocument::documentReset, this, [this] {
    // A new document: the frames on screen stay with its first table (or, when there
    // are none, it gets the frames it had the last time).
    parkedFrames_.clear();
    comparison_->forgetAll();
    shownTableId_ = document_->tableId(document_->currentTable());
    openRememberedFrames();
  });
  connect(document_, &EditorDocument::undoStateChanged, this, [this] {
    updateUndoActions();
    refreshTableTabTexts();
  });
  connect(document_, &EditorDocument::modifiedChanged, this, &MainWindow::refreshTableTabTexts);
  shownTableId_ = document_->tableId(0);
  rebuildTableTabs();
}

void MainWindow::rebuildTableTabs() {
  const QSignalBlocker block(tableTabs_);
  while (tableTabs_->count() > 0)
    tableTabs_->removeTab(0);
  const QStringList names = document_->tableNames();
  for (const QString& name : names)
    tableTabs_->addTab(name.isEmpty() ? tr("Table") : name);
  refreshTableTabTexts();
  tableTabs_->setCurrentIndex(document_->currentTable());
  tableTabs_->setVisible(names.size() > 1 || !names.first().isEmpty());
  // The frames of a removed table go with it.
  for (auto it = parkedFrames_.begin(); it != parkedFrames_.end();) {
    bool exists = false;
    for (int i = 0; i < document_->tableCount(); ++i)
      exists = exists || document_->tableId(i) == it->first;
    it = exists ? std::next(it) : parkedFrames_.erase(it);
  }
  updateEmptyFrameText();
  a_.removeTable->setEnabled(document_->tableCount() > 1);
  a_.nextTable->setEnabled(document_->tableCount() > 1);
  a_.previousTable->setEnabled(document_->tableCount() > 1);
  rebuildTableMenus();
  updateTitle();
}

void MainWindow::refreshTableTabTexts() {
  // A table with unsaved edits says so on its tab, as the title does for the file.
  for (int i = 0; i < tableTabs_->count() && i < document_->tableCount(); ++i) {
    const QString name = document_->tableName(i);
    tableTabs_->setTabText(
        i, (name.isEmpty() ? tr("Table") : name) + (document_->isTableModified(i) ? "*" : ""));
  }
}

void MainWindow::updateEmptyFrameText() {
  // In a set, the frames asked for are the current table's (its camera's).
  const QString table = document_->tableName(document_->currentTable());
  imageArea_->primary()->setEmptyText(
      table.isEmpty() || document_->tableCount() < 2
          ? QString()
          : tr("Open table %1's camera frames (Ctrl+Shift+O) or drop them here").arg(table));
}

void MainWindow::showCurrentTable() {
  {
    const QSignalBlocker block(tableTabs_);
    tableTabs_->setCurrentIndex(document_->currentTable());
  }
  const int id = document_->tableId(document_->currentTable());
  const int previousId = shownTableId_;
  if (id != shownTableId_) {
    parkedFrames_[shownTableId_] = frames_->take();
    auto parked = parkedFrames_.find(id);
    if (parked != parkedFrames_.end()) {
      frames_->restore(std::move(parked->second));
      parkedFrames_.erase(parked);
    }
    shownTableId_ = id;
    openRememberedFrames();
  }
  // Each table keeps its own comparison; say so when this one takes one up again.
  comparison_->tableShown(previousId, id);
  if (comparison_->active() && id != previousId)
    statusBar()->showMessage(
        tr("Table %1 is compared with %2").arg(document_->tableName(document_->currentTable()),
                                               comparison_->name()),
        6000);
  updateEmptyFrameText();
  rebuildTableMenus();
  updateTitle();
}

QString MainWindow::tableFramesKey() const {
  // Per file and table name; hashed, since a path's slashes would make groups.
  const QString table = document_->tableName(document_->currentTable());
  if (document_->path().isEmpty() || table.isEmpty()) return {};
  const QByteArray hash = QCryptographicHash::hash((document_->path() + '\n' + table).toUtf8(),
                                                   QCryptographicHash::Sha1);
  return "tableFrames/" + QString::fromLatin1(hash.toHex().left(16));
}

void MainWindow::openRememberedFrames() {
  // Only into an empty library: frames the user has open are never replaced.
  if (frames_->count() > 0 || !frames_->problems().empty()) return;
  const QString key = tableFramesKey();
  if (key.isEmpty()) return;
  const QStringList remembered = QSettings().value(key).toStringList();
  if (!remembered.isEmpty()) frames_->open(remembered);
}

void MainWindow::rememberTableFrames() {
  const QString key = tableFramesKey();
  if (!key.isEmpty()) QSettings().setValue(key, frames_->opened());
}

namespace {
// Why the document refuses a name for a table other than `except` ("" if it takes it).
TableNameDialog::Refusal refusalOf(const EditorDocument* document, int except) {
  return [document, except](const QString& name) {
    const ctab::Status ok = document->checkTableName(name, except);
    return ok ? QString() : QString::fromStdString(ok.error().message);
  };
}
}  // namespace

void MainWindow::addTableDialog(bool copyCurrent) {
  // A copy is proposed as "NAME_copy" (table names take no spaces), numbered when taken.
  QString proposal = document_->tableCount() == 1 ? "bottom" : QString();
  if (copyCurrent) {
    const QString current = document_->tableName(document_->currentTable());
    const QString base = (current.isEmpty() ? "table1" : current) + "_copy";
    proposal = base;
    for (int n = 2; !document_->checkTableName(proposal, -1); ++n)
      proposal = base + QString::number(n);
  }
  TableNameDialog dialog(
      copyCurrent ? tr("Duplicate table") : tr("Add table"),
      tr("Name of the new table (letters, digits, _ and -), e.g. top, bottom, robot3:"), proposal,
      refusalOf(document_, -1), this);
  if (dialog.exec() != QDialog::Accepted) return;
  const ctab::Status added = document_->addTable(dialog.name(), copyCurrent);
  if (!added) {
    showError(QString::fromStdString(added.error().message));
    return;
  }
  statusBar()->showMessage(
      tr("Added table %1: open its frames (each table keeps its own)").arg(dialog.name()), 6000);
}

void MainWindow::renameTableDialog(int index) {
  TableNameDialog dialog(tr("Rename table"),
                         tr("New name of table %1:").arg(document_->tableName(index)),
                         document_->tableName(index), refusalOf(document_, index), this);
  if (dialog.exec() != QDialog::Accepted) return;
  const ctab::Status renamed = document_->renameTable(index, dialog.name());
  if (!renamed) showError(QString::fromStdString(renamed.error().message));
}

void MainWindow::removeTableDialog(int index) {
  if (document_->tableCount() < 2) return;
  QMessageBox box(QMessageBox::Question, tr("Remove table"),
                  tr("Remove table %1 and its undo history from the document?")
                      .arg(document_->tableName(index)),
                  QMessageBox::Ok | QMessageBox::Cancel, this);
  box.setObjectName("removeTableBox");
  box.setInformativeText(tr("This cannot be undone; the file keeps it until you save."));
  if (box.exec() != QMessageBox::Ok) return;
  const ctab::Status removed = document_->removeTable(index);
  if (!removed) showError(QString::fromStdString(removed.error().message));
}

void MainWindow::rebuildTableMenus() {
  if (!copyFromTableMenu_) return;
  copyFromTableMenu_->clear();
  compareWithTableMenu_->clear();
  for (int i = 0; i < document_->tableCount(); ++i) {
    if (i == document_->currentTable()) continue;
    const QString name = document_->tableName(i);
    copyFromTableMenu_->addAction(name, this, [this, i] { copyClassesFromTable(i); });
    compareWithTableMenu_->addAction(name, this, [this, i] { compareWithTable(i); });
  }
  compareWithTableMenu_->setEnabled(!compareWithTableMenu_->isEmpty());
  updateFreeCellActions();
}

void MainWindow::copyClassesFromTable(int index) {
  copyClassesFrom(document_->tableContent(index), tr("table %1").arg(document_->tableName(index)));
}

void MainWindow::copyClassesFrom(const ctab::TableDocument& source, const QString& name) {
  const auto shared = ctab::sharedClassNames(document_->classes(), source.classes);
  if (shared.empty()) {
    showError(tr("%1 has no class of this table's names").arg(name));
    return;
  }
  CopyClassesDialog dialog(name, shared, this);
  if (dialog.exec() != QDialog::Accepted || dialog.chosen().empty()) return;
  auto changed = document_->copyClassesFrom(source, name, dialog.chosen(), dialog.mode());
  if (!changed) {
    showError(QString::fromStdString(changed.error().message));
    return;
  }
  statusBar()->showMessage(tr("Copied from %1: %n cell(s) changed", "", changed.value()).arg(name),
                           6000);
}

void MainWindow::compareWithTable(int index) {
  const QString name = tr("table %1").arg(document_->tableName(index));
  comparison_->compareWith(document_->tableContent(index), name, document_->tableId(index));
  showComparison(name);
}

void MainWindow::showComparison(const QString& name) {
  QMessageBox box(QMessageBox::Information, tr("Compared with %1").arg(name),
                  comparison_->summary(), QMessageBox::Ok, this);
  box.setObjectName("comparisonBox");
  box.setInformativeText(
      comparison_->legend() + "\n\n" +
      tr("Differing cells are outlined in magenta in the colour space, and the frame's "
         "pixels whose class would change are tinted and outlined in magenta. Each table "
         "keeps its own comparison."));
  box.exec();
}

void MainWindow::updateUndoActions() {
  // Enabled whenever the table has a step to undo: a blocked linked step says why
  // when tried, instead of a greyed-out action that does not.
  a_.undo->setEnabled(document_->undoStack()->canUndo());
  a_.redo->setEnabled(document_->undoStack()->canRedo());
  const QString undo = document_->undoText(), redo = document_->redoText();
  // The Edit menu and the tooltips name the step; the toolbar's buttons stay short,
  // or a long name ("Copy orange, yellow, ... from table top") pushes the brush's
  // sizes into the toolbar's overflow.
  a_.undo->setText(undo.isEmpty() ? tr("&Undo") : tr("&Undo %1").arg(undo));
  a_.redo->setText(redo.isEmpty() ? tr("&Redo") : tr("&Redo %1").arg(redo));
  a_.undo->setIconText(tr("Undo"));
  a_.redo->setIconText(tr("Redo"));
  a_.undo->setToolTip(tr("%1  (%2)")
                          .arg(undo.isEmpty() ? tr("Undo") : tr("Undo %1").arg(undo))
                          .arg(QKeySequence(QKeySequence::Undo).toString(QKeySequence::NativeText)));
  a_.redo->setToolTip(tr("%1  (Ctrl+Shift+Z)").arg(redo.isEmpty() ? tr("Redo") : tr("Redo %1").arg(redo)));
  const QString undoWhy = document_->undoBlocker(), redoWhy = document_->redoBlocker();
  a_.undo->setStatusTip(undoWhy);
  a_.redo->setStatusTip(redoWhy);
}

}  // namespace studio
