// For the editor run as a child process by a test (studio_*_helper): lines for the
// parent on stdout, strokes sent to the real canvas, modal boxes answered as they
// appear. The helpers link no QtTest: they are the editor, driven from inside.
#pragma once

#include <cstdio>
#include <functional>

#include <QApplication>
#include <QMessageBox>
#include <QMouseEvent>
#include <QTimer>

#include "views/image_canvas.h"
#include "views/view_transform.h"

namespace studio::child {

inline void say(const char* line) {
  std::printf("%s\n", line);
  std::fflush(stdout);
}

/// A brush stroke from image pixel `from` to `to`, as the mouse would make it.
inline void stroke(ImageCanvas* canvas, QPoint from, QPoint to) {
  auto view = [canvas](QPoint p) {
    return canvas->transform()->toView(QPointF(p) + QPointF(0.5, 0.5)).toPoint();
  };
  auto send = [canvas](QEvent::Type type, QPoint at, Qt::MouseButton button,
                       Qt::MouseButtons buttons) {
    QMouseEvent e(type, at, canvas->mapToGlobal(at), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(canvas, &e);
  };
  send(QEvent::MouseButtonPress, view(from), Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= 8; ++i)
    send(QEvent::MouseMove, view(from + (to - from) * i / 8), Qt::NoButton, Qt::LeftButton);
  send(QEvent::MouseButtonRelease, view(to), Qt::LeftButton, Qt::NoButton);
}

/// Answers every modal box as it appears.
inline void answerBoxes(std::function<void(QMessageBox*)> answer) {
  auto* timer = new QTimer(qApp);
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [answer] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) answer(box);
  });
  timer->start();
}

}  // namespace studio::child
