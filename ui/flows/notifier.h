// How the flows speak to the user: a passing line in the status bar, or an error that
// stops the flow, in the status bar and in a box the user closes. One object, so that
// every flow says things the same way and tests can listen to what was said.
#pragma once

#include <QObject>
#include <QString>

class QMainWindow;

namespace studio {

class Notifier : public QObject {
  Q_OBJECT
 public:
  explicit Notifier(QMainWindow* window);

  /// A line in the status bar for `milliseconds`.
  void say(const QString& text, int milliseconds = 4000);
  /// The error in the status bar and in a box (object name "errorBox") over the window.
  void error(const QString& message);

  QMainWindow* window() const { return window_; }

 signals:
  void said(const QString& text);

 private:
  QMainWindow* window_;
};

}  // namespace studio
