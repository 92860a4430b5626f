#include "document/table_edit_command.h"

#include "document/editor_document.h"

namespace studio {

TableEditCommand::TableEditCommand(EditorDocument* document, int tableId, DocumentStep step,
                                   const QString& text, int stroke, int link)
    : document_(document), tableId_(tableId), step_(std::move(step)), stroke_(stroke), link_(link) {
  setText(text);
}

void TableEditCommand::redo() {
  document_->applyFromCommand(tableId_, step_, true);
}

void TableEditCommand::undo() {
  document_->applyFromCommand(tableId_, step_, false);
}

int linkOf(const QUndoCommand* command) {
  const auto* edit = dynamic_cast<const TableEditCommand*>(command);
  return edit ? edit->link() : 0;
}

bool TableEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const TableEditCommand*>(other);
  if (!next || next->stroke_ != stroke_ || stroke_ == 0) return false;
  if (step_.classes || next->step_.classes || bool(step_.cdt) != bool(next->step_.cdt))
    return false;
  step_.changes = composeChanges(step_.changes, next->step_.changes);
  step_.changes.shrink_to_fit();  // the history keeps it: no room for more
  if (step_.cdt) step_.cdt->after = next->step_.cdt->after;
  const bool cdtUnchanged = !step_.cdt || step_.cdt->before == step_.cdt->after;
  setObsolete(step_.changes.empty() && cdtUnchanged);
  return true;
}

ctab::ChangeList composeChanges(const ctab::ChangeList& first, const ctab::ChangeList& second) {
  ctab::ChangeList out;
  out.reserve(first.size() + second.size());
  std::size_t i = 0, j = 0;
  while (i < first.size() || j < second.size()) {
    if (j == second.size() || (i < first.size() && first[i].index < second[j].index)) {
      out.push_back(first[i++]);
    } else if (i == first.size() || second[j].index < first[i].index) {
      out.push_back(second[j++]);
    } else {
      const ctab::CellChange joined{first[i].index, first[i].before, second[j].after};
      if (joined.before != joined.after) out.push_back(joined);
      ++i;
      ++j;
    }
  }
  return out;
}

MetadataCommand::MetadataCommand(EditorDocument* document, int tableId, ctab::Metadata before,
                                 ctab::Metadata after)
    : document_(document), tableId_(tableId), before_(std::move(before)), after_(std::move(after)) {
  setText(QObject::tr("Edit metadata"));
}

void MetadataCommand::redo() {
  document_->setMetadataFromCommand(tableId_, after_);
}

void MetadataCommand::undo() {
  document_->setMetadataFromCommand(tableId_, before_);
}

ClicksCommand::ClicksCommand(EditorDocument* document, int tableId,
                             std::vector<ctab::CalibrationClick> before,
                             std::vector<ctab::CalibrationClick> after, const QString& text)
    : document_(document), tableId_(tableId), before_(std::move(before)), after_(std::move(after)) {
  setText(text);
}

void ClicksCommand::redo() {
  document_->setClicksFromCommand(tableId_, after_);
}

void ClicksCommand::undo() {
  document_->setClicksFromCommand(tableId_, before_);
}

}  // namespace studio
