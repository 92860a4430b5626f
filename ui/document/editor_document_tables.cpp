// EditorDocument's tables (a .ctab set shown as tabs) and the undo and redo that
// keep a linked step, one class edit of every table, together.
#include "document/editor_document.h"
#include "document/table_edit_command.h"

namespace studio {

EditorDocument::~EditorDocument() {
  // A stack being destroyed still signals its index; by then the window that listens
  // is half destroyed too (the document is its child).
  for (Table& t : tables_)
    t.undo->disconnect(this);
}

EditorDocument::Table EditorDocument::makeTable(std::string name) {
  Table t;
  t.id = nextTableId_++;
  t.name = std::move(name);
  t.undo = std::make_unique<QUndoStack>();
  t.undo->setUndoLimit(0);  // no practical depth limit: commands hold changed cells only
  QUndoStack* stack = t.undo.get();
  connect(stack, &QUndoStack::cleanChanged, this, &EditorDocument::updateModified);
  connect(stack, &QUndoStack::indexChanged, this, &EditorDocument::undoStateChanged);
  return t;
}

EditorDocument::Table* EditorDocument::tableWithId(int id) {
  for (Table& t : tables_)
    if (t.id == id) return &t;
  return nullptr;
}

void EditorDocument::updateModified() {
  bool modified = structureChanged_;
  for (const Table& t : tables_)
    modified = modified || !t.undo->isClean();
  if (modified == modified_) return;
  modified_ = modified;
  emit modifiedChanged(modified);
}

void EditorDocument::markStructureChanged() {
  structureChanged_ = true;
  updateModified();
  emit tablesChanged();
}

QString EditorDocument::tableName(int index) const {
  return QString::fromStdString(tables_.at(static_cast<std::size_t>(index)).name);
}

QStringList EditorDocument::tableNames() const {
  QStringList names;
  for (const Table& t : tables_)
    names << QString::fromStdString(t.name);
  return names;
}

bool EditorDocument::isTableModified(int index) const {
  return !tables_.at(static_cast<std::size_t>(index)).undo->isClean();
}

int EditorDocument::tableId(int index) const {
  return tables_.at(static_cast<std::size_t>(index)).id;
}

void EditorDocument::setCurrentTable(int index) {
  if (index == current_ || index < 0 || index >= tableCount()) return;
  // The current table's state lives in doc_ and cdt_: park it, bring the other in.
  Table& from = table_();
  from.cells = std::move(doc_.table);
  from.metadata = std::move(doc_.metadata);
  from.clicks = std::move(doc_.clicks);
  from.cdt = std::move(cdt_);
  const bool wasCdt = from.cdt.has_value();
  current_ = index;
  Table& to = table_();
  doc_.table = std::move(to.cells);
  doc_.metadata = std::move(to.metadata);
  doc_.clicks = std::move(to.clicks);
  cdt_ = std::move(to.cdt);
  to.cdt.reset();
  emit currentTableChanged(index);
  if (wasCdt != cdt_.has_value()) emit cdtModeChanged(cdt_.has_value());
  emit cellsChanged(0);
  emit tableChanged();
  emit metadataChanged();
  emit clicksChanged();
  emit undoStateChanged();
}

ctab::TableDocument EditorDocument::tableContent(int index) const {
  if (index == current_) return doc_;
  const Table& t = tables_.at(static_cast<std::size_t>(index));
  return ctab::TableDocument{doc_.classes, t.cells, t.metadata, t.clicks};
}

ctab::TableSet EditorDocument::contentSet() const {
  if (tables_.size() == 1 && tables_[0].name.empty()) return ctab::setOf(doc_);
  ctab::TableSet set;
  set.classes = doc_.classes;
  set.metadata = setMetadata_;
  for (int i = 0; i < tableCount(); ++i) {
    ctab::TableDocument doc = tableContent(i);
    // A table keeps of its metadata what differs from the set's.
    ctab::Metadata own;
    for (const auto& [key, value] : doc.metadata) {
      auto shared = set.metadata.find(key);
      if (shared == set.metadata.end() || shared->second != value) own[key] = value;
    }
    set.tables.push_back(ctab::NamedTable{tables_[static_cast<std::size_t>(i)].name,
                                          std::move(doc.table), std::move(own),
                                          std::move(doc.clicks)});
  }
  return set;
}

ctab::Status EditorDocument::checkTableName(const QString& name, int except) const {
  // The other tables' names as the core checks a set's: an unnamed table counts as
  // the "table1" it becomes once there are two.
  ctab::TableSet others;
  for (int i = 0; i < tableCount(); ++i)
    if (i != except) {
      const std::string& taken = tables_[static_cast<std::size_t>(i)].name;
      others.tables.push_back(ctab::NamedTable{taken.empty() ? "table1" : taken, {}, {}});
    }
  if (auto why = ctab::invalidTableName(others, name.toStdString()))
    return ctab::Error{"table name '" + name.toStdString() + "': " + *why};
  return {};
}

ctab::Status EditorDocument::addTable(const QString& name, bool copyCurrent) {
  if (const ctab::Status ok = checkTableName(name, -1); !ok) return ok;
  if (tables_.size() == 1 && tables_[0].name.empty()) tables_[0].name = "table1";
  Table t = makeTable(name.toStdString());
  if (copyCurrent) {
    t.cells = doc_.table;
    t.metadata = doc_.metadata;
    t.cdt = cdt_;
  }
  tables_.push_back(std::move(t));
  markStructureChanged();
  setCurrentTable(tableCount() - 1);
  return {};
}

ctab::Status EditorDocument::renameTable(int index, const QString& name) {
  if (index < 0 || index >= tableCount()) return ctab::Error{"no table " + std::to_string(index)};
  if (name.toStdString() == tables_[static_cast<std::size_t>(index)].name) return {};
  if (const ctab::Status ok = checkTableName(name, index); !ok) return ok;
  tables_[static_cast<std::size_t>(index)].name = name.toStdString();
  markStructureChanged();
  return {};
}

ctab::Status EditorDocument::removeTable(int index) {
  if (index < 0 || index >= tableCount()) return ctab::Error{"no table " + std::to_string(index)};
  if (tableCount() == 1) return ctab::Error{"the document's last table cannot be removed"};
  if (index == current_) setCurrentTable(index == 0 ? 1 : index - 1);
  const bool beforeCurrent = index < current_;
  tables_[static_cast<std::size_t>(index)].undo->disconnect(this);  // it signals as it goes
  tables_.erase(tables_.begin() + index);
  if (beforeCurrent) --current_;
  markStructureChanged();
  emit currentTableChanged(current_);
  return {};
}

QString EditorDocument::linkBlocker(bool undoing) const {
  const QUndoStack* stack = table_().undo.get();
  const int at = undoing ? stack->index() - 1 : stack->index();
  const int link = linkOf(stack->command(at));
  if (!link) return {};
  for (const Table& t : tables_) {
    if (&t == &table_()) continue;
    const QUndoStack* other = t.undo.get();
    if (linkOf(other->command(undoing ? other->index() - 1 : other->index())) != link)
      return undoing ? tr("\"%1\" changed every table: undo the later edits of table %2 first")
                           .arg(stack->undoText(), QString::fromStdString(t.name))
                     : tr("\"%1\" changes every table, and table %2 was edited since it was "
                          "undone")
                           .arg(stack->redoText(), QString::fromStdString(t.name));
  }
  return {};
}

QString EditorDocument::undoBlocker() const {
  return linkBlocker(true);
}
QString EditorDocument::redoBlocker() const {
  return linkBlocker(false);
}
bool EditorDocument::canUndo() const {
  return table_().undo->canUndo() && undoBlocker().isEmpty();
}
bool EditorDocument::canRedo() const {
  return table_().undo->canRedo() && redoBlocker().isEmpty();
}
QString EditorDocument::undoText() const {
  return table_().undo->undoText();
}
QString EditorDocument::redoText() const {
  return table_().undo->redoText();
}

void EditorDocument::undo() {
  if (!canUndo()) return;
  QUndoStack* stack = table_().undo.get();
  // The other tables' parts first: the current table's signals come last, when every
  // table is back in the same classes.
  if (linkOf(stack->command(stack->index() - 1)))
    for (Table& t : tables_)
      if (&t != &table_()) t.undo->undo();
  stack->undo();
}

void EditorDocument::redo() {
  if (!canRedo()) return;
  QUndoStack* stack = table_().undo.get();
  if (linkOf(stack->command(stack->index())))
    for (Table& t : tables_)
      if (&t != &table_()) t.undo->redo();
  stack->redo();
}

}  // namespace studio
