// The Problems panel: each frame that could not be opened, with its reason (the core's
// one line naming the file). Its dock is shown only when there is something in it.
#pragma once

#include <QListWidget>

namespace studio {

class FrameLibrary;

class ProblemsPanel : public QListWidget {
  Q_OBJECT
 public:
  ProblemsPanel(FrameLibrary* frames, QWidget* parent = nullptr);

 signals:
  /// The list was refilled: `count` problems (0: the dock can go).
  void problemsShown(int count);

 private:
  void refresh();
  FrameLibrary* frames_;
};

}  // namespace studio
