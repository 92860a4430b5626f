// EditorDocument: the document's files, painting, whole-table operations, CDT mode
// and clicks (its tables: editor_document_tables.cpp; class edits:
// editor_document_classes.cpp).
#include "document/editor_document.h"

#include <QFileInfo>

#include "document/table_edit_command.h"

namespace studio {

EditorDocument::EditorDocument(QObject* parent) : QObject(parent) {
  tables_.push_back(makeTable(""));
}

QString EditorDocument::displayName() const {
  return path_.isEmpty() ? tr("Untitled") : QFileInfo(path_).fileName();
}

void EditorDocument::reset(ctab::TableDocument content, const QString& path) {
  resetSet(ctab::setOf(content), path);
}

void EditorDocument::resetSet(ctab::TableSet set, const QString& path) {
  if (set.tables.empty()) set.tables.push_back(ctab::NamedTable{});
  std::vector<Table> tables;
  for (std::size_t i = 0; i < set.tables.size(); ++i) {
    Table t = makeTable(set.tables[i].name);
    ctab::TableDocument doc = ctab::documentOf(set, i);
    t.cells = std::move(doc.table);
    t.metadata = std::move(doc.metadata);
    t.clicks = std::move(doc.clicks);
    tables.push_back(std::move(t));
  }
  // The old stacks go, and their commands with them; a stack being destroyed still
  // signals, when nothing of this document may be asked.
  for (Table& t : tables_)
    t.undo->disconnect(this);
  tables_ = std::move(tables);
  current_ = 0;
  doc_.classes = std::move(set.classes);
  doc_.table = std::move(tables_[0].cells);
  doc_.metadata = std::move(tables_[0].metadata);
  doc_.clicks = std::move(tables_[0].clicks);
  setMetadata_ = std::move(set.metadata);
  cdt_.reset();
  preview_.reset();
  path_ = path;
  diskStamp_ = path.isEmpty() ? ctab::FileStamp{} : ctab::stampFile(path.toStdString());
  structureChanged_ = false;
  modified_ = false;
  emit documentReset();
  emit tablesChanged();
  emit currentTableChanged(0);
  emit cdtModeChanged(false);
  emit classesChanged();
  emit tableChanged();
  emit metadataChanged();
  emit clicksChanged();
  emit pathChanged();
  emit modifiedChanged(false);
  emit undoStateChanged();
}

ctab::Status EditorDocument::open(const QString& path, const ctab::LoadOptions& options) {
  const auto format = ctab::formatFromPath(path.toStdString());
  const QString absolute = QFileInfo(path).absoluteFilePath();
  if (format == ctab::TableFormat::Cdt && !options.classes) {
    // A .cdt is a document of its own: its rectangles, edited in CDT mode.
    auto loaded = ctab::loadCdt(path.toStdString());
    if (!loaded) return loaded.error();
    ctab::ColorDetectionTable cdt = std::move(loaded->cdt);
    reset(ctab::TableDocument{cdt.classes(), cdt.rasterize(), loaded->metadata}, absolute);
    cdt_ = std::move(cdt);
    emit cdtModeChanged(true);
    emit tableChanged();
    return {};
  }
  auto loaded = ctab::loadTableSet(path.toStdString(), options);
  if (!loaded) return loaded.error();
  // Only our own format is the document's file; other formats are imported copies
  // that Save must not overwrite in a lossy format unasked.
  resetSet(std::move(loaded.value()), format == ctab::TableFormat::Ctab ? absolute : QString());
  return {};
}

ctab::Result<ctab::SaveWarnings> EditorDocument::saveAs(const QString& path) {
  const bool asCdt = ctab::formatFromPath(path.toStdString()) == ctab::TableFormat::Cdt;
  const bool isSet = tables_.size() > 1 || !tables_[0].name.empty();
  if (asCdt && isSet)
    return ctab::Error{path.toStdString() +
                       ": a .cdt holds one table: save the set as a .ctab, or export the table"};
  if (asCdt && !cdt_)
    return ctab::Error{path.toStdString() +
                       ": a .cdt document holds rectangles: switch to CDT mode first, or export"};
  ctab::Result<ctab::SaveWarnings> saved = ctab::SaveWarnings{};
  if (isSet) {
    if (tables_.size() > 1) ctab::stampCreatedIfMissing(setMetadata_);
    ctab::stampCreatedIfMissing(doc_.metadata);
    saved = ctab::saveTableSet(path.toStdString(), contentSet());
    if (!saved) return saved;
  } else {
    ctab::Metadata metadata = doc_.metadata;
    ctab::stampCreatedIfMissing(metadata);
    if (asCdt) {
      const ctab::Status written =
          ctab::saveCdt(path.toStdString(), ctab::CdtDocument{*cdt_, metadata});
      if (!written) return written.error();
    } else {
      ctab::TableDocument toSave = doc_;
      toSave.metadata = metadata;
      saved = ctab::saveTable(path.toStdString(), toSave);
      if (!saved) return saved;
    }
    doc_.metadata = metadata;
  }
  const QString absolute = QFileInfo(path).absoluteFilePath();
  diskStamp_ = ctab::stampFile(absolute.toStdString());
  if (absolute != path_) {
    path_ = absolute;
    emit pathChanged();
  }
  structureChanged_ = false;
  for (Table& t : tables_)
    t.undo->setClean();
  updateModified();
  return saved;
}

bool EditorDocument::changedOnDisk() const {
  if (path_.isEmpty()) return false;
  const ctab::FileStamp now = ctab::stampFile(path_.toStdString());
  return now.exists && now != diskStamp_;
}

ctab::Result<ctab::SaveWarnings> EditorDocument::exportTo(const QString& path) const {
  return ctab::saveTable(path.toStdString(), doc_);
}

ctab::Result<ctab::EncodedTable> EditorDocument::encodeExport(
    const QString& path, const ctab::SaveOptions& options) const {
  return ctab::encodeTable(path.toStdString(), doc_, options);
}

ctab::Status EditorDocument::importFrom(const QString& path, const ctab::LoadOptions& options) {
  auto loaded = ctab::loadTable(path.toStdString(), options);
  if (!loaded) return loaded.error();
  return importDocument(loaded.value(), QFileInfo(path).fileName());
}

ctab::Status EditorDocument::importDocument(const ctab::TableDocument& imported,
                                            const QString& fileName,
                                            const ctab::ForeignClassMap& mapping) {
  DocumentStep step;
  if (tables_.size() > 1 && imported.classes != doc_.classes) {
    // The tables share their classes: the file's cells come in under the set's
    // classes of the same names, or those the mapping gives (or are left out).
    auto translated = ctab::translateClasses(imported, doc_.classes, mapping);
    if (!translated) return ctab::Error{fileName.toStdString() + ": " + translated.error().message};
    step.changes = ctab::diff(doc_.table, translated.value());
  } else {
    step.changes = ctab::diff(doc_.table, imported.table);
    if (imported.classes != doc_.classes)
      step.classes = std::make_pair(doc_.classes, imported.classes);
  }
  // Imported cells are free cells: the import leaves CDT mode (undo brings it back).
  if (cdt_) step.setCdtChange(cdt_, DocumentStep::OptionalCdt{});
  push(new TableEditCommand(this, table_().id, std::move(step), tr("Import %1").arg(fileName)));
  return {};
}

namespace {
// A brush dab in CDT mode, by the core's rules: Add grows the chosen classes'
// rectangles to the colours, Replace also cuts them out of the other classes', Remove
// cuts the chosen classes', Erase every class's.
template <typename Grow, typename Cut>
void paintCdt(ctab::ColorDetectionTable& cdt, ctab::PaintOp op, ctab::ClassBits classes,
              Grow&& grow, Cut&& cut) {
  const int n = cdt.classes().size();
  for (int c = 0; c < n; ++c) {
    const bool chosen = (classes >> c) & 1u;
    const bool grows = chosen && (op == ctab::PaintOp::Add || op == ctab::PaintOp::SetExclusive);
    const bool cuts = (op == ctab::PaintOp::Clear) || (op == ctab::PaintOp::Remove && chosen) ||
                      (op == ctab::PaintOp::SetExclusive && !chosen);
    if (grows) grow(c);
    if (cuts) cut(c);
  }
}
}  // namespace

int EditorDocument::paintColours(int stroke, const std::vector<ctab::Ycbcr>& colours, int radius,
                                 ctab::PaintOp op, ctab::ClassBits classes) {
  if (cdt_) {
    // Rectangles grow by the pixels' own colours (the paper's rule) and are cut
    // by the pixels' cells, so that an erased pixel is unclassified afterwards.
    ctab::ColorDetectionTable next = *cdt_;
    paintCdt(
        next, op, classes,
        [&](int c) {
          for (const ctab::Ycbcr& colour : colours)
            next.addColor(c, colour);
        },
        [&](int c) {
          for (const ctab::Ycbcr& colour : colours)
            next.deleteCell(c, ctab::cellIndex(colour.y, colour.cb, colour.cr));
        });
    return pushCdtEdit(std::move(next), paintOpName(op), stroke);
  }
  // Paint to learn the changed cells, then hand them to the stack, whose redo()
  // writes them again: the command stays the one place that changes the table.
  ctab::ChangeList changes = doc_.table.paint(colours, radius, op, classes);
  doc_.table.revert(changes);
  const int changed = static_cast<int>(changes.size());
  pushEdit(std::move(changes), paintOpName(op), stroke);
  return changed;
}

int EditorDocument::paintCells(int stroke, const std::vector<std::uint32_t>& cells,
                               ctab::PaintOp op, ctab::ClassBits classes) {
  if (cdt_) {
    ctab::ColorDetectionTable next = *cdt_;
    paintCdt(
        next, op, classes,
        [&](int c) {
          for (std::uint32_t cell : cells)
            next.addCell(c, cell);
        },
        [&](int c) {
          for (std::uint32_t cell : cells)
            next.deleteCell(c, cell);
        });
    return pushCdtEdit(std::move(next), paintOpName(op) + tr(" in slice"), stroke);
  }
  ctab::ChangeList changes = doc_.table.paintCells(cells, op, classes);
  doc_.table.revert(changes);
  const int changed = static_cast<int>(changes.size());
  pushEdit(std::move(changes), paintOpName(op) + tr(" in slice"), stroke);
  return changed;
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
  if (cdt_) return 0;  // cells, not rectangles: free painting only (the menu says so)
  ctab::ChangeList changes =
      changesOf(doc_.table, [bit](ctab::ColorTable& t) { return t.grow(bit); });
  const int n = static_cast<int>(changes.size());
  pushEdit(std::move(changes), tr("Grow %1").arg(className(bit)), 0);
  return n;
}

int EditorDocument::shrinkClass(int bit) {
  if (cdt_) return 0;
  ctab::ChangeList changes =
      changesOf(doc_.table, [bit](ctab::ColorTable& t) { return t.shrink(bit); });
  const int n = static_cast<int>(changes.size());
  pushEdit(std::move(changes), tr("Shrink %1").arg(className(bit)), 0);
  return n;
}

int EditorDocument::clearClass(int bit) {
  if (cdt_) {
    ctab::ColorDetectionTable next = *cdt_;
    for (int level = 0; level < ctab::kCdtLevels; ++level)
      next.setRect(bit, level, std::nullopt);
    return pushCdtEdit(std::move(next), tr("Clear %1").arg(className(bit)), 0);
  }
  ctab::ChangeList changes = changesOf(doc_.table, [bit](ctab::ColorTable& t) {
    return t.clearEverywhere(ctab::ClassBits(1u << bit));
  });
  const int n = static_cast<int>(changes.size());
  pushEdit(std::move(changes), tr("Clear %1").arg(className(bit)), 0);
  return n;
}

int EditorDocument::clearAll() {
  if (cdt_) {
    return pushCdtEdit(ctab::ColorDetectionTable(doc_.classes), tr("Clear all"), 0);
  }
  ctab::ChangeList changes = ctab::diff(doc_.table, ctab::ColorTable());
  const int n = static_cast<int>(changes.size());
  pushEdit(std::move(changes), tr("Clear all"), 0);
  return n;
}

ctab::Result<int> EditorDocument::copyClassesFrom(const ctab::TableDocument& source,
                                                  const QString& sourceName,
                                                  const std::vector<std::string>& names,
                                                  ctab::ClassCopyMode mode) {
  if (cdt_) return ctab::Error{"copying cells needs free painting: leave CDT mode first"};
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
  DocumentStep step;
  step.changes = std::move(changes);
  step.changes.shrink_to_fit();  // kept for the session: no room for more
  push(new TableEditCommand(this, table_().id, std::move(step), text, stroke));
}

int EditorDocument::pushCdtEdit(ctab::ColorDetectionTable next, const QString& text, int stroke) {
  if (next == *cdt_) return 0;
  DocumentStep step;
  step.changes = ctab::diff(doc_.table, next.rasterize());
  const int changed = static_cast<int>(step.changes.size());
  step.setCdtChange(cdt_, DocumentStep::OptionalCdt(std::move(next)));
  push(new TableEditCommand(this, table_().id, std::move(step), text, stroke));
  return changed;
}

EditorDocument::CdtConversion EditorDocument::cdtConversion() const {
  auto cdt = ctab::ColorDetectionTable::fromTable(doc_.table, doc_.classes);
  ctab::ChangeList changes = ctab::diff(doc_.table, cdt.rasterize());
  return CdtConversion{std::move(cdt), std::move(changes)};
}

int EditorDocument::enterCdtMode(CdtConversion conversion) {
  if (cdt_) return 0;
  DocumentStep step;
  step.changes = std::move(conversion.changes);
  const int n = static_cast<int>(step.changes.size());
  step.setCdtChange(DocumentStep::OptionalCdt{},
                    DocumentStep::OptionalCdt(std::move(conversion.cdt)));
  push(new TableEditCommand(this, table_().id, std::move(step), tr("Switch to CDT mode")));
  return n;
}

void EditorDocument::leaveCdtMode() {
  if (!cdt_) return;
  DocumentStep step;  // the cells stay: they are the rasterization already
  step.setCdtChange(cdt_, DocumentStep::OptionalCdt{});
  push(new TableEditCommand(this, table_().id, std::move(step), tr("Switch to free painting")));
}

void EditorDocument::setCdtRect(int stroke, int classIndex, int level,
                                std::optional<ctab::CdtRect> rect) {
  if (!cdt_) return;
  ctab::ColorDetectionTable next = *cdt_;
  next.setRect(classIndex, level, rect);
  pushCdtEdit(std::move(next), tr("Move %1's edge").arg(className(classIndex)), stroke);
}

void EditorDocument::setMetadata(const ctab::Metadata& metadata) {
  if (metadata == doc_.metadata) return;
  push(new MetadataCommand(this, table_().id, doc_.metadata, metadata));
}

void EditorDocument::applyFromCommand(int tableId, const DocumentStep& step, bool forward) {
  if (step.classes) doc_.classes = forward ? step.classes->second : step.classes->first;
  if (tableId != table_().id) {
    // Another table's part of a linked step: its cells change, no view shows them.
    Table* t = tableWithId(tableId);
    if (!t) return;
    if (step.cdt) t->cdt = forward ? step.cdt->after : step.cdt->before;
    if (forward)
      t->cells.apply(step.changes);
    else
      t->cells.revert(step.changes);
    return;
  }
  // The whole state first, the signals after: no view sees cells of one class set
  // with the names of another.
  const bool wasCdt = cdt_.has_value();
  if (step.cdt) cdt_ = forward ? step.cdt->after : step.cdt->before;
  if (forward)
    doc_.table.apply(step.changes);
  else
    doc_.table.revert(step.changes);
  if (step.mapping)
    emit classesRemapped(forward ? *step.mapping
                                 : ctab::inverseMapping(*step.mapping, step.classes->first));
  if (step.classes) emit classesChanged();
  if (wasCdt != cdt_.has_value()) emit cdtModeChanged(cdt_.has_value());
  emit cellsChanged(static_cast<int>(step.changes.size()));
  emit tableChanged();
}

void EditorDocument::recover(ctab::TableSet set, const QString& path) {
  resetSet(std::move(set), path);
  // Recovered work is unsaved work: the document stays modified until the next save.
  structureChanged_ = true;
  updateModified();
}

void EditorDocument::addClick(ctab::CalibrationClick click) {
  std::vector<ctab::CalibrationClick> after = doc_.clicks;
  const bool none = click.classBit < 0;
  const QString what = none ? tr("none") : className(click.classBit);
  after.push_back(std::move(click));
  push(new ClicksCommand(this, table_().id, doc_.clicks, std::move(after),
                         tr("Click %1").arg(what)));
}

void EditorDocument::removeClick(std::size_t index) {
  if (index >= doc_.clicks.size()) return;
  std::vector<ctab::CalibrationClick> after = doc_.clicks;
  after.erase(after.begin() + static_cast<std::ptrdiff_t>(index));
  push(new ClicksCommand(this, table_().id, doc_.clicks, std::move(after), tr("Remove a click")));
}

void EditorDocument::setClicksFromCommand(int tableId,
                                          const std::vector<ctab::CalibrationClick>& clicks) {
  if (tableId != table_().id) {
    if (Table* t = tableWithId(tableId)) t->clicks = clicks;
    return;
  }
  doc_.clicks = clicks;
  emit clicksChanged();
}

void EditorDocument::setCalibrationPreview(std::optional<ctab::ColorTable> preview) {
  if (!preview && !preview_) return;
  preview_ = std::move(preview);
  emit cellsChanged(0);
  emit tableChanged();
}

int EditorDocument::replaceCells(const ctab::ColorTable& cells, const QString& text) {
  ctab::ChangeList changes = ctab::diff(doc_.table, cells);
  const int n = static_cast<int>(changes.size());
  pushEdit(std::move(changes), text, 0);
  return n;
}

void EditorDocument::setMetadataFromCommand(int tableId, const ctab::Metadata& metadata) {
  if (tableId != table_().id) {
    if (Table* t = tableWithId(tableId)) t->metadata = metadata;
    return;
  }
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
