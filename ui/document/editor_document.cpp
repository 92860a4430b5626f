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
  cdt_.reset();
  path_ = path;
  undo_.setClean();
  emit documentReset();
  emit cdtModeChanged(false);
  emit classesChanged();
  emit tableChanged();
  emit metadataChanged();
  emit pathChanged();
  emit modifiedChanged(false);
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
  auto loaded = ctab::loadTable(path.toStdString(), options);
  if (!loaded) return loaded.error();
  // Only our own format is the document's file; other formats are imported copies
  // that Save must not overwrite in a lossy format unasked. So is a .ctab of several
  // tables (until the editor shows them as tabs): the first is edited, and saving it
  // over the set would drop the others.
  const bool ownFile = format == ctab::TableFormat::Ctab && tablesIn(path) <= 1;
  reset(std::move(loaded.value()), ownFile ? absolute : QString());
  return {};
}

std::size_t EditorDocument::tablesIn(const QString& path) {
  if (ctab::formatFromPath(path.toStdString()) != ctab::TableFormat::Ctab ||
      !QFileInfo::exists(path))
    return 0;
  auto set = ctab::loadTableSet(path.toStdString());
  return set ? set->tables.size() : 0;
}

ctab::Result<ctab::SaveWarnings> EditorDocument::saveAs(const QString& path) {
  const bool asCdt = ctab::formatFromPath(path.toStdString()) == ctab::TableFormat::Cdt;
  if (asCdt && !cdt_)
    return ctab::Error{path.toStdString() +
                       ": a .cdt document holds rectangles: switch to CDT mode first, or export"};
  if (const std::size_t tables = tablesIn(path); tables > 1)
    return ctab::Error{path.toStdString() + ": holds " + std::to_string(tables) +
                       " tables; the editor saves one table and would drop the others: "
                       "choose another file"};
  ctab::Metadata metadata = doc_.metadata;
  ctab::stampCreatedIfMissing(metadata);
  ctab::Result<ctab::SaveWarnings> saved = ctab::SaveWarnings{};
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

ctab::Result<ctab::EncodedTable> EditorDocument::encodeExport(
    const QString& path, const ctab::SaveOptions& options) const {
  return ctab::encodeTable(path.toStdString(), doc_, options);
}

ctab::Status EditorDocument::importFrom(const QString& path, const ctab::LoadOptions& options) {
  auto loaded = ctab::loadTable(path.toStdString(), options);
  if (!loaded) return loaded.error();
  importDocument(loaded.value(), QFileInfo(path).fileName());
  return {};
}

void EditorDocument::importDocument(const ctab::TableDocument& imported, const QString& fileName) {
  const ctab::TableDocument* loaded = &imported;
  DocumentStep step;
  step.changes = ctab::diff(doc_.table, loaded->table);
  if (loaded->classes != doc_.classes) step.classes = std::make_pair(doc_.classes, loaded->classes);
  // Imported cells are free cells: the import leaves CDT mode (undo brings it back).
  if (cdt_) step.setCdtChange(cdt_, DocumentStep::OptionalCdt{});
  undo_.push(new TableEditCommand(this, std::move(step), tr("Import %1").arg(fileName)));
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

void EditorDocument::paintColours(int stroke, const std::vector<ctab::Ycbcr>& colours, int radius,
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
    pushCdtEdit(std::move(next), paintOpName(op), stroke);
    return;
  }
  // Paint to learn the changed cells, then hand them to the stack, whose redo()
  // writes them again: the command stays the one place that changes the table.
  ctab::ChangeList changes = doc_.table.paint(colours, radius, op, classes);
  doc_.table.revert(changes);
  pushEdit(std::move(changes), paintOpName(op), stroke);
}

void EditorDocument::paintCells(int stroke, const std::vector<std::uint32_t>& cells,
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
    pushCdtEdit(std::move(next), paintOpName(op) + tr(" in slice"), stroke);
    return;
  }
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
  undo_.push(new TableEditCommand(this, std::move(step), text, stroke));
}

int EditorDocument::pushCdtEdit(ctab::ColorDetectionTable next, const QString& text, int stroke) {
  if (next == *cdt_) return 0;
  DocumentStep step;
  step.changes = ctab::diff(doc_.table, next.rasterize());
  const int changed = static_cast<int>(step.changes.size());
  step.setCdtChange(cdt_, DocumentStep::OptionalCdt(std::move(next)));
  undo_.push(new TableEditCommand(this, std::move(step), text, stroke));
  return changed;
}

void EditorDocument::pushClassEdit(ctab::Result<ctab::ClassMapping> mapping, const QString& text) {
  if (!mapping) return;
  if (mapping->classes == doc_.classes) return;  // e.g. a name set to itself
  DocumentStep step;
  step.changes = ctab::remapChanges(doc_.table, mapping.value());
  step.classes = std::make_pair(doc_.classes, mapping->classes);
  if (cdt_)
    step.setCdtChange(cdt_, DocumentStep::OptionalCdt(ctab::remapCdt(*cdt_, mapping.value())));
  step.mapping = std::move(mapping.value());
  undo_.push(new TableEditCommand(this, std::move(step), text));
}

QString EditorDocument::className(int bit) const {
  return QString::fromStdString(doc_.classes.describe(ctab::ClassBits(1u << bit)));
}

ctab::Status EditorDocument::renameClass(int bit, const QString& name) {
  auto mapping = ctab::renameClass(doc_.classes, bit, name.toStdString());
  if (!mapping) return mapping.error();
  pushClassEdit(std::move(mapping), tr("Rename %1 to %2").arg(className(bit), name));
  return {};
}

ctab::Status EditorDocument::recolourClass(int bit, ctab::Rgb colour) {
  auto mapping = ctab::recolourClass(doc_.classes, bit, colour);
  if (!mapping) return mapping.error();
  pushClassEdit(std::move(mapping), tr("Recolour %1").arg(className(bit)));
  return {};
}

ctab::Status EditorDocument::addClass(const QString& name) {
  const std::string n = name.toStdString();
  auto mapping = ctab::addClass(doc_.classes,
                                ctab::BaseClass{n, ctab::defaultColorFor(n, doc_.classes.size())});
  if (!mapping) return mapping.error();
  pushClassEdit(std::move(mapping), tr("Add class %1").arg(name));
  return {};
}

ctab::Status EditorDocument::removeClass(int bit) {
  auto mapping = ctab::removeClass(doc_.classes, bit);
  if (!mapping) return mapping.error();
  pushClassEdit(std::move(mapping), tr("Remove class %1").arg(className(bit)));
  return {};
}

ctab::Status EditorDocument::moveClass(int from, int to) {
  const int n = doc_.classes.size();
  if (from < 0 || from >= n || to < 0 || to >= n)
    return ctab::Error{"no class position " + std::to_string(from < 0 || from >= n ? from : to)};
  std::vector<int> order;
  for (int i = 0; i < n; ++i)
    if (i != from) order.push_back(i);
  order.insert(order.begin() + to, from);
  auto mapping = ctab::reorderClasses(doc_.classes, order);
  if (!mapping) return mapping.error();
  pushClassEdit(std::move(mapping), tr("Move %1").arg(className(from)));
  return {};
}

int EditorDocument::cellsWithClass(int bit) const {
  const ctab::TableStats stats = ctab::computeStats(doc_.table);
  const auto b = static_cast<std::size_t>(bit);
  return static_cast<int>(stats.exact[b] + stats.inAmbiguous[b]);
}

int EditorDocument::cdtConversionChanges() const {
  if (cdt_) return 0;
  const auto cdt = ctab::ColorDetectionTable::fromTable(doc_.table, doc_.classes);
  return static_cast<int>(ctab::diff(doc_.table, cdt.rasterize()).size());
}

int EditorDocument::enterCdtMode() {
  if (cdt_) return 0;
  auto cdt = ctab::ColorDetectionTable::fromTable(doc_.table, doc_.classes);
  DocumentStep step;
  step.changes = ctab::diff(doc_.table, cdt.rasterize());
  const int n = static_cast<int>(step.changes.size());
  step.setCdtChange(DocumentStep::OptionalCdt{}, DocumentStep::OptionalCdt(std::move(cdt)));
  undo_.push(new TableEditCommand(this, std::move(step), tr("Switch to CDT mode")));
  return n;
}

void EditorDocument::leaveCdtMode() {
  if (!cdt_) return;
  DocumentStep step;  // the cells stay: they are the rasterization already
  step.setCdtChange(cdt_, DocumentStep::OptionalCdt{});
  undo_.push(new TableEditCommand(this, std::move(step), tr("Switch to free painting")));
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
  undo_.push(new MetadataCommand(this, doc_.metadata, metadata));
}

void EditorDocument::applyFromCommand(const DocumentStep& step, bool forward) {
  // The whole state first, the signals after: no view sees cells of one class set
  // with the names of another.
  const bool wasCdt = cdt_.has_value();
  if (step.classes) doc_.classes = forward ? step.classes->second : step.classes->first;
  if (step.cdtChanges) cdt_ = forward ? step.cdtAfter : step.cdtBefore;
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

void EditorDocument::recover(ctab::TableDocument content, const QString& path) {
  reset(std::move(content), path);
  // Recovered work is unsaved work: the stack stays dirty until the next save.
  undo_.resetClean();
  emit modifiedChanged(true);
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
