// The live source in the status bar, where SSL-Vision users look for it: "Capture: X
// fps | Display: Y fps", a warning while the source is lossy (its colours are not the
// robot's raw ones), and a Reconnect button once it stopped. Hidden without a source.
#pragma once

#include <QWidget>

class QLabel;
class QToolButton;
class QAction;

namespace studio {

class LiveSourceFlow;

class LiveStatus : public QWidget {
  Q_OBJECT
 public:
  LiveStatus(LiveSourceFlow* live, QAction* reconnect, QWidget* parent = nullptr);

  QLabel* rates() const { return rates_; }
  QLabel* lossyWarning() const { return lossy_; }

 private:
  void refresh();

  LiveSourceFlow* live_;
  QLabel *rates_, *lossy_;
  QToolButton* reconnect_;
};

}  // namespace studio
