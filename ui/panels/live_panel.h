// The Live dock: what plays and how it goes (frames captured and dropped by the
// display, the recorder's history and the memory it takes), the history's length (a
// setting), the keep folder, and a button for each live action. Its dock shows itself
// when a source opens.
#pragma once

#include <QWidget>

class QLabel;
class QSpinBox;

namespace studio {

class EditorActions;
class LiveSourceFlow;

class LivePanel : public QWidget {
  Q_OBJECT
 public:
  LivePanel(LiveSourceFlow* live, const EditorActions& actions, QWidget* parent = nullptr);

  QSpinBox* historyFrames() const { return history_; }

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void refresh();
  void revealOnOpen();
  void showElidedTexts();

  QString sourceText_, keepText_;  ///< whole, as their labels' tooltips
  LiveSourceFlow* live_;
  QLabel *source_, *state_, *counts_, *memory_, *keepFolder_;
  QSpinBox* history_;
};

}  // namespace studio
