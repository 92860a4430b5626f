#include "panels/problems_panel.h"

#include "document/frame_library.h"

namespace studio {

ProblemsPanel::ProblemsPanel(FrameLibrary* frames, QWidget* parent)
    : QListWidget(parent), frames_(frames) {
  setObjectName("problemsList");
  connect(frames_, &FrameLibrary::problemsChanged, this, &ProblemsPanel::refresh);
}

void ProblemsPanel::refresh() {
  clear();
  for (const FrameProblem& p : frames_->problems())
    addItem(p.reason);
  emit problemsShown(count());
}

}  // namespace studio
