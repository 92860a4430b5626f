// Wakes the window's thread from any other, through an eventfd that a QSocketNotifier
// watches. The capture thread touches no Qt object at all (a queued invokeMethod
// posts into Qt's event queue, guarded by a lock that ThreadSanitizer cannot see);
// what it hands over travels under the core's own mutexes. Wakes coalesce: many
// before the window looks are one woken().
#pragma once

#include <QObject>

class QSocketNotifier;

namespace studio {

class ThreadWake : public QObject {
  Q_OBJECT
 public:
  explicit ThreadWake(QObject* parent = nullptr);
  ~ThreadWake() override;

  /// Any thread; async-signal-safe.
  void wake() const;

 signals:
  /// On the thread the object lives in.
  void woken();

 private:
  int fd_ = -1;
  QSocketNotifier* notifier_ = nullptr;
};

}  // namespace studio
