#include "document/editor_document.h"

#include <QFileInfo>

#include "document/table_edit_command.h"

namespace studio {

EditorDocument::EditorDocument(QObject* parent) : QObject(parent) {
  undo_.setUndoLimit(0);  // no practical depth limit: commands hold changed cells only
  connect(&undo_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

QString EditorDocument::displayName() const {
  return path_.isEmpty() ? tr("Untitled") : QFileInfo(path_).fileName();
}

void EditorDocument::reset(ctab::TableDocument content, const QString& path) {
  undo_.clear();
  doc_ = std::move(content);
  path_ = path;
  undo_.setClean();
  emit documentReset();
  emit classesChanged();
  emit tableChanged();
  emit metadataChanged();
  emit pathChanged();
  emit modifiedChanged(false);
}

ctab::Status EditorDocument::open(const QString& path, const ctab::LoadOptions& options) {
  auto loaded = ctab::loadTable(path.toStdString(), options);
  if (!loaded) return loaded.error();
  // Only our own format is the document's file; other formats are imported copies
  // that Save must not overwrite in a lossy format unasked.
  const bool own = ctab::formatFromPath(path.toStdString()) == ctab::TableFormat::Ctab;
  reset(std::move(loaded.value()), own ? QFileInfo(path).absoluteFilePath() : QString());
  return {};
}

ctab::Result<ctab::SaveWarnings> EditorDocument::saveAs(const QString& path) {
  ctab::TableDocument toSave = doc_;
  ctab::stampCreatedIfMissing(toSave.metadata);
  auto saved = ctab::saveTable(path.toStdString(), toSave);
  if (!saved) return saved;
  doc_.metadata = toSave.metadata;
  const QString absolute = QFileInfo(path).absoluteFilePath();
  if (absolute != path_) {
    path_ = absolute;
    emit pathChanged();
  }
  undo_.setClean();
  return saved;
}

ctab::Result<ctab::SaveWarnings> EditorDocument::exportTo(const QString& path) const {
  return ctab::saveTable(path.toStdString(), doc_);
}

ctab::Status EditorDocument::importFrom(const QString& path, const ctab::LoadOptions& options) {
  auto loaded = ctab::loadTable(path.toStdString(), options);
  if (!loaded) return loaded.error();
  auto* command = new TableEditCommand(this, ctab::diff(doc_.table, loaded->table),
                                       tr("Import %1").arg(QFileInfo(path).fileName()));
  if (loaded->classes != doc_.classes) command->setClassChange(doc_.classes, loaded->classes);
  undo_.push(command);
  return {};
}

void EditorDocument::paintColours(int stroke, const std::vector<ctab::Ycbcr>& colours, int radius,
                                  ctab::PaintOp op, ctab::ClassBits classes) {
  // Paint to learn the changed cells, then hand them to the stack, whose redo()
  // writes them again: the command stays the one place that changes the table.
  ctab::ChangeList changes = doc_.table.paint(colours, radius, op, classes);
  doc_.table.revert(changes);
  pushEdit(std::move(changes), paintOpName(op), stroke);
}

void EditorDocument::paintCells(int stroke, const std::vector<std::uint32_t>& cells,
                                ctab::PaintOp op, ctab::ClassBits classes) {
  ctab::ChangeList changes = doc_.table.paintCells(cells, op, classes);
  doc_.table.revert(changes);
  pushEdit(std::move(changes), paintOpName(op) + tr(" in slice"), stroke);
}

namespace {
// Runs a table operation of the core on a copy and returns its changes, so that the
// document itself only ever changes through a command.
template <typename Operation>
ctab::ChangeList changesOf(const ctab::ColorTable& table, Operation&& operation) {
  ctab::ColorTable copy = table;
  return operation(copy);
}
}  // namespace

int EditorDocument::growClass(int bit) {
  ctab::ChangeList changes =
      changesOf(doc_.table, [bit](ctab::ColorTable& t) { return t.grow(bit); });
  const int n = static_cast<int>(changes.size());
  pushEdit(std::move(changes),
           tr("Grow %1").arg(QString::fromStdString(doc_.classes.describe(1u << bit))), 0);
  return n;
}

int EditorDocument::shrinkClass(int bit) {
  ctab::ChangeList changes =
      changesOf(doc_.table, [bit](ctab::ColorTable& t) { return t.shrink(bit); });
  const int n = static_cast<int>(changes.size());
  pushEdit(std::move(changes),
           tr("Shrink %1").arg(QString::fromStdString(doc_.classes.describe(1u << bit))), 0);
  return n;
}

int EditorDocument::clearClass(int bit) {
  ctab::ChangeList changes = changesOf(doc_.table, [bit](ctab::ColorTable& t) {
    return t.clearEverywhere(ctab::ClassBits(1u << bit));
  });
  const int n = static_cast<int>(changes.size());
  pushEdit(std::move(changes),
           tr("Clear %1").arg(QString::fromStdString(doc_.classes.describe(1u << bit))), 0);
  return n;
}

int EditorDocument::clearAll() {
  ctab::ChangeList changes = ctab::diff(doc_.table, ctab::ColorTable());
  const int n = static_cast<int>(changes.size());
  pushEdit(std::move(changes), tr("Clear all"), 0);
  return n;
}

ctab::Result<int> EditorDocument::copyClassesFrom(const ctab::TableDocument& source,
                                                  const QString& sourceName,
                                                  const std::vector<std::string>& names,
                                                  ctab::ClassCopyMode mode) {
  auto changes = ctab::copyClasses(doc_, source, names, mode);
  if (!changes) return changes.error();
  QStringList list;
  for (const std::string& n : names)
    list << QString::fromStdString(n);
  const int n = static_cast<int>(changes->size());
  pushEdit(std::move(changes.value()), tr("Copy %1 from %2").arg(list.join(", "), sourceName), 0);
  return n;
}

void EditorDocument::pushEdit(ctab::ChangeList changes, const QString& text, int stroke) {
  if (changes.empty()) return;  // nothing changed: no empty step in the history
  undo_.push(new TableEditCommand(this, std::move(changes), text, stroke));
}

void EditorDocument::setMetadata(const ctab::Metadata& metadata) {
  if (metadata == doc_.metadata) return;
  undo_.push(new MetadataCommand(this, doc_.metadata, metadata));
}

void EditorDocument::applyFromCommand(const ctab::ChangeList& changes, bool forward) {
  if (forward)
    doc_.table.apply(changes);
  else
    doc_.table.revert(changes);
  emit cellsChanged(static_cast<int>(changes.size()));
  emit tableChanged();
}

void EditorDocument::recover(ctab::TableDocument content, const QString& path) {
  reset(std::move(content), path);
  // Recovered work is unsaved work: the stack stays dirty until the next save.
  undo_.resetClean();
  emit modifiedChanged(true);
}

void EditorDocument::setClassesFromCommand(const ctab::ClassSet& classes) {
  doc_.classes = classes;
  emit classesChanged();
}

void EditorDocument::setMetadataFromCommand(const ctab::Metadata& metadata) {
  doc_.metadata = metadata;
  emit metadataChanged();
}

QString paintOpName(ctab::PaintOp op) {
  switch (op) {
    case ctab::PaintOp::Add:
      return EditorDocument::tr("Add");
    case ctab::PaintOp::SetExclusive:
      return EditorDocument::tr("Replace");
    case ctab::PaintOp::Remove:
      return EditorDocument::tr("Remove class");
    case ctab::PaintOp::Clear:
      return EditorDocument::tr("Erase");
  }
  return {};
}

}  // namespace studio
