// EditorDocument's class edits: rename, recolour, add, remove and move. The tables
// share their classes, so one edit is one linked step in every table's history.
#include "document/editor_document.h"
#include "document/table_edit_command.h"

namespace studio {

void EditorDocument::pushClassEdit(ctab::Result<ctab::ClassMapping> mapping, const QString& text) {
  if (!mapping) return;
  if (mapping->classes == doc_.classes) return;  // e.g. a name set to itself
  // Every table's step first (each from the classes as they are), then the pushes,
  // each of which applies its step at once. The current table's goes last, so that
  // its signals find every table in the new classes.
  auto stepFor = [&](const ctab::ColorTable& cells,
                     const std::optional<ctab::ColorDetectionTable>& cdt) {
    DocumentStep step;
    step.changes = ctab::remapChanges(cells, mapping.value());
    step.classes = std::make_pair(doc_.classes, mapping->classes);
    if (cdt)
      step.setCdtChange(cdt, DocumentStep::OptionalCdt(ctab::remapCdt(*cdt, mapping.value())));
    return step;
  };
  const int link = tables_.size() > 1 ? nextLink_++ : 0;
  std::vector<std::pair<Table*, DocumentStep>> others;
  for (Table& t : tables_)
    if (&t != &table_()) others.emplace_back(&t, stepFor(t.cells, t.cdt));
  DocumentStep step = stepFor(doc_.table, cdt_);
  step.mapping = std::move(mapping.value());
  for (auto& [t, s] : others)
    t->undo->push(new TableEditCommand(this, t->id, std::move(s), text, 0, link));
  push(new TableEditCommand(this, table_().id, std::move(step), text, 0, link));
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

}  // namespace studio
