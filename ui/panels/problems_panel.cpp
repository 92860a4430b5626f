#include "panels/problems_panel.h"

#include "document/frame_library.h"

namespace studio {

ProblemsPanel::ProblemsPanel(FrameLibrary* frames, QWidget* parent)
    : QListWidget(parent), frames_(frames) {
  setObjectName("problemsList");
  connect(frames_, &FrameLibrary::problemsChanged, this, &ProblemsPanel::refresh);
}

void ProblemsPanel::setGroup(const QString& group, const QStringList& lines) {
  if (lines.isEmpty() ? groups_.erase(group) == 0 : groups_[group] == lines) return;
  if (!lines.isEmpty()) groups_[group] = lines;
  refresh();
}

void ProblemsPanel::refresh() {
  clear();
  for (const FrameProblem& p : frames_->problems())
    addItem(p.reason);
  for (const auto& [group, lines] : groups_)
    addItems(lines);
  emit problemsShown(count());
}

}  // namespace studio
