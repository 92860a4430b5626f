// The Problems panel: each frame that could not be opened, with its reason (the core's
// one line naming the file), and the problems other parts report in named groups (the
// calibration's clicks whose frames are not open, a table's load warnings). Its dock
// is shown only when there is something in it.
#pragma once

#include <map>

#include <QListWidget>
#include <QStringList>

namespace studio {

class FrameLibrary;

class ProblemsPanel : public QListWidget {
  Q_OBJECT
 public:
  ProblemsPanel(FrameLibrary* frames, QWidget* parent = nullptr);

  /// Replaces the lines of one group (empty: the group is gone).
  void setGroup(const QString& group, const QStringList& lines);

 signals:
  /// The list was refilled: `count` problems (0: the dock can go).
  void problemsShown(int count);

 private:
  void refresh();
  FrameLibrary* frames_;
  std::map<QString, QStringList> groups_;
};

}  // namespace studio
