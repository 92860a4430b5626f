#include "flows/notifier.h"

#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>

namespace studio {

Notifier::Notifier(QMainWindow* window) : QObject(window), window_(window) {}

void Notifier::say(const QString& text, int milliseconds) {
  window_->statusBar()->showMessage(text, milliseconds);
  emit said(text);
}

void Notifier::error(const QString& message) {
  say(message, 10000);
  QMessageBox box(QMessageBox::Warning, tr("Colortable Studio"), message, QMessageBox::Ok, window_);
  box.setObjectName("errorBox");
  box.exec();
}

}  // namespace studio
