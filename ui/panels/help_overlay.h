// F1: every mouse and key binding over the window, read from the actions themselves
// (so the list cannot drift from the shortcuts), plus the mouse gestures.
#pragma once

#include <QList>
#include <QWidget>

class QAction;

namespace studio {

class HelpOverlay : public QWidget {
  Q_OBJECT
 public:
  explicit HelpOverlay(QWidget* parent);
  void setActions(const QList<QAction*>& actions) { actions_ = actions; }
  /// The bindings as text, one per line ("Ctrl+Z  Undo").
  QStringList bindings() const;
  void toggle();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  QList<QAction*> actions_;
};

}  // namespace studio
