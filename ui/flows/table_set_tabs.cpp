#include "flows/table_set_tabs.h"

#include <QAction>
#include <QCryptographicHash>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QTabBar>

#include "actions/editor_actions.h"
#include "dialogs/table_name_dialog.h"
#include "document/editor_document.h"
#include "flows/notifier.h"
#include "preview/comparison_preview.h"
#include "views/image_canvas.h"

namespace studio {
namespace {
// Why the document refuses a name for a table other than `except` ("" if it takes it).
TableNameDialog::Refusal refusalOf(const EditorDocument* document, int except) {
  return [document, except](const QString& name) {
    const ctab::Status ok = document->checkTableName(name, except);
    return ok ? QString() : QString::fromStdString(ok.error().message);
  };
}
}  // namespace

TableSetTabs::TableSetTabs(EditorDocument* document, FrameLibrary* frames,
                           ComparisonPreview* comparison, ImageCanvas* canvas, Notifier* notifier,
                           QWidget* parent)
    : QObject(parent),
      document_(document),
      frames_(frames),
      comparison_(comparison),
      canvas_(canvas),
      notifier_(notifier),
      tabs_(new QTabBar(parent)) {
  tabs_->setObjectName("tableTabs");
  tabs_->setDocumentMode(true);
  tabs_->setExpanding(false);
  tabs_->setDrawBase(false);
  tabs_->setContextMenuPolicy(Qt::CustomContextMenu);
  tabs_->setToolTip(
      tr("The document's tables (e.g. one per camera): each keeps its own frames and undo "
         "history. Double-click to rename."));
  connect(tabs_, &QTabBar::currentChanged, this, [this](int index) {
    if (index >= 0) document_->setCurrentTable(index);
  });
  connect(tabs_, &QTabBar::tabBarDoubleClicked, this, [this](int index) {
    if (index >= 0) renameTableDialog(index);
  });
  connect(tabs_, &QTabBar::customContextMenuRequested, this, [this](QPoint at) {
    const int index = tabs_->tabAt(at);
    if (index < 0 || !actions_) return;
    QMenu menu(tabs_);
    menu.addAction(tr("Rename..."), this, [this, index] { renameTableDialog(index); });
    menu.addAction(actions_->addTable);
    menu.addAction(actions_->duplicateTable);
    menu.addAction(tr("Remove"), this, [this, index] { removeTableDialog(index); })
        ->setEnabled(document_->tableCount() > 1);
    menu.exec(tabs_->mapToGlobal(at));
  });
  connect(document_, &EditorDocument::tablesChanged, this, &TableSetTabs::rebuildTabs);
  connect(document_, &EditorDocument::currentTableChanged, this, &TableSetTabs::showCurrentTable);
  connect(document_, &EditorDocument::documentReset, this, [this] {
    // A new document: the frames on screen stay with its first table (or, when there
    // are none, it gets the frames it had the last time).
    parkedFrames_.clear();
    comparison_->forgetAll();
    shownTableId_ = document_->tableId(document_->currentTable());
    openRememberedFrames();
  });
  connect(document_, &EditorDocument::undoStateChanged, this, &TableSetTabs::refreshTabTexts);
  connect(document_, &EditorDocument::modifiedChanged, this, &TableSetTabs::refreshTabTexts);
  shownTableId_ = document_->tableId(0);
}

void TableSetTabs::bindActions(const EditorActions& a, QMenu* copyFromTable,
                               QMenu* compareWithTable) {
  actions_ = &a;
  copyFromTable_ = copyFromTable;
  compareWithTable_ = compareWithTable;
  connect(a.addTable, &QAction::triggered, this, [this] { addTableDialog(false); });
  connect(a.duplicateTable, &QAction::triggered, this, [this] { addTableDialog(true); });
  connect(a.renameTable, &QAction::triggered, this,
          [this] { renameTableDialog(document_->currentTable()); });
  connect(a.removeTable, &QAction::triggered, this,
          [this] { removeTableDialog(document_->currentTable()); });
  auto cycle = [this](int by) {
    const int n = document_->tableCount();
    document_->setCurrentTable((document_->currentTable() + by + n) % n);
  };
  connect(a.nextTable, &QAction::triggered, this, [cycle] { cycle(1); });
  connect(a.previousTable, &QAction::triggered, this, [cycle] { cycle(-1); });
  rebuildTabs();
}

void TableSetTabs::rebuildTabs() {
  {
    const QSignalBlocker block(tabs_);
    while (tabs_->count() > 0)
      tabs_->removeTab(0);
    const QStringList names = document_->tableNames();
    for (const QString& name : names)
      tabs_->addTab(name.isEmpty() ? tr("Table") : name);
    refreshTabTexts();
    tabs_->setCurrentIndex(document_->currentTable());
    tabs_->setVisible(names.size() > 1 || !names.first().isEmpty());
  }
  // The frames of a removed table go with it.
  for (auto it = parkedFrames_.begin(); it != parkedFrames_.end();) {
    bool exists = false;
    for (int i = 0; i < document_->tableCount(); ++i)
      exists = exists || document_->tableId(i) == it->first;
    it = exists ? std::next(it) : parkedFrames_.erase(it);
  }
  updateEmptyFrameText();
  if (actions_) {
    const bool several = document_->tableCount() > 1;
    actions_->removeTable->setEnabled(several);
    actions_->nextTable->setEnabled(several);
    actions_->previousTable->setEnabled(several);
  }
  rebuildTableMenus();
  emit tablesShown();
}

void TableSetTabs::refreshTabTexts() {
  // A table with unsaved edits says so on its tab, as the title does for the file.
  for (int i = 0; i < tabs_->count() && i < document_->tableCount(); ++i) {
    const QString name = document_->tableName(i);
    tabs_->setTabText(i, (name.isEmpty() ? tr("Table") : name) +
                             (document_->isTableModified(i) ? "*" : ""));
  }
}

void TableSetTabs::updateEmptyFrameText() {
  // In a set, the frames asked for are the current table's (its camera's).
  const QString table = document_->tableName(document_->currentTable());
  canvas_->setEmptyText(
      table.isEmpty() || document_->tableCount() < 2
          ? QString()
          : tr("Open table %1's camera frames (Ctrl+Shift+O) or drop them here").arg(table));
}

void TableSetTabs::showCurrentTable() {
  {
    const QSignalBlocker block(tabs_);
    tabs_->setCurrentIndex(document_->currentTable());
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
    notifier_->say(tr("Table %1 is compared with %2")
                       .arg(document_->tableName(document_->currentTable()), comparison_->name()),
                   6000);
  updateEmptyFrameText();
  rebuildTableMenus();
  emit tablesShown();
}

QString TableSetTabs::framesKey() const {
  // Per file and table name; hashed, since a path's slashes would make groups.
  const QString table = document_->tableName(document_->currentTable());
  if (document_->path().isEmpty() || table.isEmpty()) return {};
  const QByteArray hash = QCryptographicHash::hash((document_->path() + '\n' + table).toUtf8(),
                                                   QCryptographicHash::Sha1);
  return "tableFrames/" + QString::fromLatin1(hash.toHex().left(16));
}

void TableSetTabs::openRememberedFrames() {
  // Only into an empty library: frames the user has open are never replaced.
  if (frames_->fileCount() > 0 || !frames_->problems().empty()) return;
  const QString key = framesKey();
  if (key.isEmpty()) return;
  const QStringList remembered = QSettings().value(key).toStringList();
  if (!remembered.isEmpty()) frames_->open(remembered);
}

void TableSetTabs::rememberFrames() {
  const QString key = framesKey();
  if (!key.isEmpty()) QSettings().setValue(key, frames_->opened());
}

void TableSetTabs::addTableDialog(bool copyCurrent) {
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
      refusalOf(document_, -1), notifier_->window());
  if (dialog.exec() != QDialog::Accepted) return;
  const ctab::Status added = document_->addTable(dialog.name(), copyCurrent);
  if (!added) {
    notifier_->error(QString::fromStdString(added.error().message));
    return;
  }
  notifier_->say(
      tr("Added table %1: open its frames (each table keeps its own)").arg(dialog.name()), 6000);
}

void TableSetTabs::renameTableDialog(int index) {
  TableNameDialog dialog(tr("Rename table"),
                         tr("New name of table %1:").arg(document_->tableName(index)),
                         document_->tableName(index), refusalOf(document_, index),
                         notifier_->window());
  if (dialog.exec() != QDialog::Accepted) return;
  const ctab::Status renamed = document_->renameTable(index, dialog.name());
  if (!renamed) notifier_->error(QString::fromStdString(renamed.error().message));
}

void TableSetTabs::removeTableDialog(int index) {
  if (document_->tableCount() < 2) return;
  QMessageBox box(QMessageBox::Question, tr("Remove table"),
                  tr("Remove table %1 and its undo history from the document?")
                      .arg(document_->tableName(index)),
                  QMessageBox::Ok | QMessageBox::Cancel, notifier_->window());
  box.setObjectName("removeTableBox");
  box.setInformativeText(tr("This cannot be undone; the file keeps it until you save."));
  if (box.exec() != QMessageBox::Ok) return;
  const ctab::Status removed = document_->removeTable(index);
  if (!removed) notifier_->error(QString::fromStdString(removed.error().message));
}

void TableSetTabs::rebuildTableMenus() {
  if (!copyFromTable_) return;
  copyFromTable_->clear();
  compareWithTable_->clear();
  for (int i = 0; i < document_->tableCount(); ++i) {
    if (i == document_->currentTable()) continue;
    const QString name = document_->tableName(i);
    copyFromTable_->addAction(name, this, [this, i] { emit copyClassesRequested(i); });
    compareWithTable_->addAction(name, this, [this, i] { emit compareRequested(i); });
  }
  copyFromTable_->setEnabled(!copyFromTable_->isEmpty());
  compareWithTable_->setEnabled(!compareWithTable_->isEmpty());
}

}  // namespace studio
