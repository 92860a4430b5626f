// F1: every mouse and key binding over the window, read from the actions themselves
// (so the list cannot drift from the shortcuts), plus the mouse gestures. The list
// flows into as many columns as the window's width holds, wraps long descriptions
// and scrolls when the window is too short for it.
#pragma once

#include <QList>
#include <QWidget>

class QAction;
class QLabel;
class QScrollArea;

namespace studio {

class HelpOverlay : public QWidget {
  Q_OBJECT
 public:
  explicit HelpOverlay(QWidget* parent);
  void setActions(const QList<QAction*>& actions);
  /// The bindings as text, one per line ("Ctrl+Z  Undo").
  QStringList bindings() const;
  void toggle();
  /// The scroll area the list is in (its bar appears when the list is taller).
  QScrollArea* scrollArea() const { return scroll_; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void rebuild();

  QList<QAction*> actions_;
  QScrollArea* scroll_;
  QLabel* list_;
  int columns_ = 0;
};

}  // namespace studio
